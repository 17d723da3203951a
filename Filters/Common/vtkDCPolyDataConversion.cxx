// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCPolyDataConversion.h"

#include "vtkDCMeshReader.h"

#include "densecorr/FileWriting.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <limits>

namespace densecorr::vtk
{

TriangleMesh toTriangleMesh(vtkPolyData* polyData, const std::string& what)
{
  if (!polyData || polyData->GetNumberOfPoints() == 0)
  {
    throw Error(what + ": the mesh is empty");
  }
  if (polyData->GetNumberOfStrips() > 0 || polyData->GetNumberOfPolys() == 0)
  {
    throw Error(what + ": expected a triangle mesh (polygons), found " +
      std::to_string(polyData->GetNumberOfPolys()) + " polygons and " +
      std::to_string(polyData->GetNumberOfStrips()) + " strips");
  }
  TriangleMesh mesh;
  const vtkIdType pointCount = polyData->GetNumberOfPoints();
  if (pointCount > std::numeric_limits<int>::max())
  {
    throw Error(
      what + ": " + std::to_string(pointCount) + " points are more than densecorr handles");
  }
  mesh.points.resize(pointCount, 3);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    double x[3];
    polyData->GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
    {
      throw Error(what + ": point " + std::to_string(i) + " has a non-finite coordinate (" +
        std::to_string(x[0]) + ", " + std::to_string(x[1]) + ", " + std::to_string(x[2]) + ")");
    }
    mesh.points.row(i) << x[0], x[1], x[2];
  }
  vtkCellArray* polys = polyData->GetPolys();
  mesh.triangles.resize(polys->GetNumberOfCells(), 3);
  vtkIdType cell = 0;
  vtkIdType size;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++cell)
  {
    if (size != 3)
    {
      throw Error(what + ": cell " + std::to_string(cell) + " has " + std::to_string(size) +
        " corners; triangulate the mesh first");
    }
    for (int k = 0; k < 3; ++k)
    {
      if (ids[k] < 0 || ids[k] >= pointCount)
      {
        throw Error(what + ": cell " + std::to_string(cell) + " refers to point " +
          std::to_string(ids[k]) + ", but there are " + std::to_string(pointCount) + " points");
      }
    }
    mesh.triangles.row(cell) << static_cast<int>(ids[0]), static_cast<int>(ids[1]),
      static_cast<int>(ids[2]);
  }
  return mesh;
}

namespace
{
vtkSmartPointer<vtkPolyData> polyDataFrom(vtkPoints* points, const Triangles& triangles)
{
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(triangles.rows(), 3 * triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = {triangles(f, 0), triangles(f, 1), triangles(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  return polyData;
}
} // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(mesh.points.rows());
  for (Eigen::Index i = 0; i < mesh.points.rows(); ++i)
  {
    points->SetPoint(i, mesh.points(i, 0), mesh.points(i, 1), mesh.points(i, 2));
  }
  return polyDataFrom(points, mesh.triangles);
}

vtkSmartPointer<vtkPolyData> toPolyData(const Points2& uv, const Triangles& triangles)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(uv.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i)
  {
    points->SetPoint(i, uv(i, 0), uv(i, 1), 0.0);
  }
  return polyDataFrom(points, triangles);
}

vtkSmartPointer<vtkPolyData> triangulateInOrder(vtkPolyData* input)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(input->GetPoints());
  output->GetPointData()->ShallowCopy(input->GetPointData());
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  // Every stage's output is triangles only: shared as they are, since copying
  // the cell data cell by cell took most of the cage's time on 1M vertices.
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips() == 0 &&
    input->GetNumberOfPolys() > 0 && input->GetPolys()->IsHomogeneous() == 3)
  {
    output->SetPolys(input->GetPolys());
    output->GetCellData()->ShallowCopy(input->GetCellData());
    return output;
  }

  vtkNew<vtkCellArray> triangles;
  vtkNew<vtkIdList> sourceCells;
  // Cell ids of vtkPolyData count verts and lines before polygons and strips.
  vtkIdType cellId = input->GetNumberOfVerts() + input->GetNumberOfLines();
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType source)
  {
    const vtkIdType ids[3] = {a, b, c};
    triangles->InsertNextCell(3, ids);
    sourceCells->InsertNextId(source);
  };
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids); ++cellId)
  {
    for (vtkIdType k = 1; k + 1 < size; ++k)
    {
      addTriangle(ids[0], ids[k], ids[k + 1], cellId);
    }
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(size, ids); ++cellId)
  {
    for (vtkIdType k = 0; k + 2 < size; ++k)
    {
      // Every other triangle of a strip is reversed to keep the orientation.
      if (k % 2 == 0)
      {
        addTriangle(ids[k], ids[k + 1], ids[k + 2], cellId);
      }
      else
      {
        addTriangle(ids[k + 1], ids[k], ids[k + 2], cellId);
      }
    }
  }
  output->SetPolys(triangles);
  output->GetCellData()->CopyAllocate(input->GetCellData(), sourceCells->GetNumberOfIds());
  for (vtkIdType t = 0; t < sourceCells->GetNumberOfIds(); ++t)
  {
    output->GetCellData()->CopyData(input->GetCellData(), sourceCells->GetId(t), t);
  }
  return output;
}

void writePolyData(vtkPolyData* polyData, const std::string& fileName, const std::string& shownName)
{
  const std::string& name = shownName.empty() ? fileName : shownName;
  vtkNew<vtkXMLPolyDataWriter> writer;
  // Encoded in memory and written by densecorr: VTK's own file writing
  // crashed on a full disk instead of failing.
  writer->WriteToOutputStringOn();
  writer->SetInputData(polyData);
  writer->SetDataModeToBinary();
  // zlib's fastest level: the map's outputs are written in a third of the
  // time of the default level 5, for files about 10% larger.
  writer->SetCompressionLevel(1);
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
  {
    throw Error(name + ": could not be encoded");
  }
  writeWholeFile(fileName, writer->GetOutputString(), name);
}

namespace
{
/// Throws naming the array and the first tuple with a NaN or infinity.
void requireFiniteArrays(vtkFieldData* data, const std::string& fileName, const char* kind)
{
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = data->GetArray(a);
    if (!array || (array->GetDataType() != VTK_DOUBLE && array->GetDataType() != VTK_FLOAT))
    {
      continue;
    }
    const int components = array->GetNumberOfComponents();
    for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
    {
      for (int c = 0; c < components; ++c)
      {
        const double value = array->GetComponent(t, c);
        if (!std::isfinite(value))
        {
          throw Error(fileName + ": " + kind + " array " +
            (array->GetName() ? array->GetName() : "(unnamed)") + " has the non-finite value " +
            std::to_string(value) + " at index " + std::to_string(t) +
            (components > 1 ? ", component " + std::to_string(c) : std::string()));
        }
      }
    }
  }
}
} // namespace

vtkSmartPointer<vtkPolyData> readMesh(const std::string& fileName)
{
  vtkNew<vtkDCMeshReader> reader;
  reader->SetFileName(fileName.c_str());
  // Errors reach the caller as an exception, not as VTK's console output:
  // the reader's own, and the executive's dump of the failed request.
  vtkNew<vtkCallbackCommand> silence;
  reader->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence);
  reader->Update();
  if (*reader->GetLastError())
  {
    throw Error(reader->GetLastError());
  }
  vtkPolyData* mesh = reader->GetOutput();
  requireFiniteArrays(mesh->GetPointData(), fileName, "point");
  requireFiniteArrays(mesh->GetCellData(), fileName, "cell");
  requireFiniteArrays(mesh->GetFieldData(), fileName, "field");
  return mesh;
}

Points2 planarPoints(vtkPolyData* mesh)
{
  Points2 uv(mesh->GetNumberOfPoints(), 2);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    uv.row(i) << x[0], x[1];
  }
  return uv;
}

void setPlanarPoints(vtkPolyData* mesh, const Points2& uv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(uv.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i)
  {
    points->SetPoint(i, uv(i, 0), uv(i, 1), 0.0);
  }
  mesh->SetPoints(points);
}

Indices toIndices(vtkDataArray* array)
{
  Indices values(array->GetNumberOfTuples());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    values[i] = static_cast<int>(array->GetComponent(i, 0));
  }
  return values;
}

vtkSmartPointer<vtkIdTypeArray> idArray(const char* name, const Indices& values)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    array->SetValue(i, values[i]);
  }
  return array;
}

Triangles toTriangles(vtkDataArray* array)
{
  Triangles triangles(array->GetNumberOfTuples(), 3);
  for (vtkIdType t = 0; t < array->GetNumberOfTuples(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      triangles(t, k) = static_cast<int>(array->GetComponent(t, k));
    }
  }
  return triangles;
}

vtkSmartPointer<vtkIdTypeArray> triangleArray(const char* name, const Triangles& triangles)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(triangles.rows());
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      array->SetTypedComponent(t, k, triangles(t, k));
    }
  }
  return array;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, const Indices& values)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(values.size());
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    array->SetValue(i, values[i]);
  }
  return array;
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, const Eigen::MatrixXd& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (Eigen::Index i = 0; i < values.rows(); ++i)
  {
    for (Eigen::Index c = 0; c < values.cols(); ++c)
    {
      array->SetTypedComponent(i, static_cast<int>(c), values(i, c));
    }
  }
  return array;
}

} // namespace densecorr::vtk
