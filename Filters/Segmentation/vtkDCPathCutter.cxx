// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCPathCutter.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/Landmarks.h"
#include "densecorr/MeshToCut.h"
#include "densecorr/PathCutter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkDCPathCutter);

namespace
{
using densecorr::vtk::doubleArray;
using densecorr::vtk::idArray;
using densecorr::vtk::intArray;

/// Carries the input's point data to every output point by its input
/// location, and the input's cell data to every output triangle (`prepared`:
/// what was cut). Points that no triangle uses, points that lie on hole
/// patches away from the input's points, and the patches' cells get the
/// arrays' null values.
void carryInputData(vtkPolyData* input, const densecorr::CutResult& cut,
  const densecorr::MeshToCut& prepared, vtkPolyData* output)
{
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  const vtkIdType points = cut.mesh.vertexCount();
  out->InterpolateAllocate(in, points);
  vtkNew<vtkIdList> corners;
  std::vector<double> weights;
  for (vtkIdType v = 0; v < points; ++v)
  {
    corners->Reset();
    weights.clear();
    bool onInput = cut.inputTriangle[v] >= 0;
    for (int k = 0; k < 3 && onInput; ++k)
    {
      const int corner = prepared.triangles(cut.inputTriangle[v], k);
      const double weight = cut.inputBarycentric(v, k);
      if (weight > 0.0)
      {
        onInput = onInput && corner < prepared.inputPoints;
        corners->InsertNextId(corner);
        weights.push_back(weight);
      }
    }
    if (onInput && !weights.empty())
    {
      out->InterpolatePoint(in, v, corners, weights.data());
    }
    else
    {
      out->NullData(v);
    }
  }
  vtkCellData* cellsIn = input->GetCellData();
  vtkCellData* cellsOut = output->GetCellData();
  cellsOut->CopyAllocate(cellsIn, cut.mesh.triangleCount());
  for (vtkIdType f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    const int from = cut.inputTriangleOfTriangle[f];
    if (from < prepared.inputTriangles)
    {
      cellsOut->CopyData(cellsIn, from, f);
    }
    else
    {
      cellsOut->NullData(f);
    }
  }
}

void addPartTables(
  const densecorr::CutResult& cut, const densecorr::CutInput& landmarks, vtkFieldData* field)
{
  vtkNew<vtkStringArray> names;
  names->SetName("LandmarkNames");
  for (const auto& name : landmarks.names)
  {
    names->InsertNextValue(name);
  }
  field->AddArray(names);
  const auto parts = static_cast<Eigen::Index>(cut.parts.size());
  vtkNew<vtkStringArray> partLandmarks;
  partLandmarks->SetName("PartLandmarks");
  densecorr::Indices euler(parts), loops(parts), genus(parts);
  for (Eigen::Index p = 0; p < parts; ++p)
  {
    const auto& part = cut.parts[p];
    std::ostringstream list;
    for (std::size_t i = 0; i < part.landmarks.size(); ++i)
    {
      list << (i ? "," : "") << landmarks.names[part.landmarks[i]];
    }
    partLandmarks->InsertNextValue(list.str());
    euler[p] = part.eulerCharacteristic;
    loops[p] = part.boundaryLoops;
    genus[p] = part.genus;
  }
  field->AddArray(partLandmarks);
  field->AddArray(intArray("PartEulerCharacteristic", euler));
  field->AddArray(intArray("PartBoundaryLoops", loops));
  field->AddArray(intArray("PartGenus", genus));
}

/// The input's triangles and point count travel with the segmented mesh, so
/// that the last stage can express its map on the input meshes.
void addInputMesh(const densecorr::MeshToCut& prepared, vtkFieldData* field)
{
  field->AddArray(densecorr::vtk::triangleArray("InputTriangles", prepared.triangles));
  densecorr::Indices count(1);
  count[0] = prepared.mesh.vertexCount();
  field->AddArray(idArray("InputPointCount", count));
  vtkNew<vtkIdTypeArray> patchStart;
  patchStart->SetName("HoleFillStart");
  patchStart->SetNumberOfComponents(2);
  patchStart->SetNumberOfTuples(1);
  patchStart->SetTypedComponent(0, 0, prepared.inputPoints);
  patchStart->SetTypedComponent(0, 1, prepared.inputTriangles);
  field->AddArray(patchStart);
  field->AddArray(intArray("FilledHoleEdges",
    Eigen::Map<const densecorr::Indices>(
      prepared.holeEdges.data(), static_cast<Eigen::Index>(prepared.holeEdges.size()))));
}

void fillPaths(const densecorr::CutResult& cut, vtkPolyData* paths)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> uncut;
  uncut->SetName("UncutPointId");
  const auto segments = static_cast<Eigen::Index>(cut.segments.size());
  densecorr::Indices from(segments), to(segments);
  Eigen::VectorXd length(segments);
  vtkNew<vtkStringArray> closedPaths;
  closedPaths->SetName("ClosedPaths");
  for (Eigen::Index s = 0; s < segments; ++s)
  {
    const auto& segment = cut.segments[s];
    lines->InsertNextCell(segment.points.rows());
    for (Eigen::Index k = 0; k < segment.points.rows(); ++k)
    {
      lines->InsertCellPoint(
        points->InsertNextPoint(segment.points(k, 0), segment.points(k, 1), segment.points(k, 2)));
      uncut->InsertNextValue(segment.uncutPoints[k]);
    }
    from[s] = segment.from;
    to[s] = segment.to;
    length[s] = segment.length;
    std::ostringstream list;
    for (std::size_t i = 0; i < segment.paths.size(); ++i)
    {
      list << (i ? "," : "") << segment.paths[i];
    }
    closedPaths->InsertNextValue(list.str());
  }
  paths->SetPoints(points);
  paths->SetLines(lines);
  paths->GetPointData()->AddArray(uncut);
  paths->GetCellData()->AddArray(intArray("FromLandmark", from));
  paths->GetCellData()->AddArray(intArray("ToLandmark", to));
  paths->GetCellData()->AddArray(doubleArray("Length", length));
  paths->GetCellData()->AddArray(closedPaths);
}
} // namespace

vtkDCPathCutter::vtkDCPathCutter()
{
  this->SetNumberOfOutputPorts(2);
}

vtkDCPathCutter::~vtkDCPathCutter()
{
  this->SetLandmarkFileName(nullptr);
}

vtkPolyData* vtkDCPathCutter::GetPaths()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

void vtkDCPathCutter::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* rawInput = vtkPolyData::GetData(inputVector[0], 0);
  if (!this->LandmarkFileName || !*this->LandmarkFileName)
  {
    throw densecorr::Error("vtkDCPathCutter: no LandmarkFileName given");
  }
  const auto side = this->Side == SOURCE ? densecorr::Side::Source : densecorr::Side::Target;
  const std::string meshName = std::string(densecorr::sideName(side)) + " mesh";
  auto input = densecorr::vtk::triangulateInOrder(rawInput);
  const auto mesh = densecorr::vtk::toTriangleMesh(input, meshName);
  const auto file = densecorr::readLandmarks(this->LandmarkFileName);
  const auto landmarks = densecorr::makeCutInput(file, side, mesh, meshName);

  densecorr::CutOptions options;
  options.method = this->GeodesicMethod == SMOOTH ? densecorr::GeodesicMethod::Smooth
                                                  : densecorr::GeodesicMethod::EdgeDijkstra;
  options.allowNonDiskParts = this->AllowNonDiskParts;
  options.snap = this->Snap;
  options.progress = this->ProgressRange(0.0, 0.95);
  const auto prepared = densecorr::meshToCut(mesh, landmarks, this->FillHoles);
  if (prepared.droppedComponents > 0)
  {
    vtkWarningMacro(<< meshName << ": " << prepared.droppedComponents
                    << " connected components hold no landmark (" << prepared.droppedTriangles
                    << " triangles): they are left out, their points unmapped");
  }
  if (!prepared.holeEdges.empty())
  {
    std::ostringstream edges;
    for (const int count : prepared.holeEdges)
    {
      edges << (edges.tellp() > 0 ? ", " : "") << count;
    }
    vtkWarningMacro(
      << meshName << ": filled " << prepared.holeEdges.size() << " holes (boundary loops of "
      << edges.str()
      << " edges) so that the paths cut it into disks; nothing maps onto the patches");
  }
  auto cut = densecorr::cutAlongPaths(prepared.mesh, prepared.landmarks, options, meshName);
  densecorr::carryToInput(prepared, cut);
  for (const auto& warning : cut.warnings)
  {
    vtkWarningMacro(<< warning);
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(densecorr::vtk::toPolyData(cut.mesh));
  carryInputData(input, cut, prepared, output);
  output->GetCellData()->AddArray(idArray("PartId", cut.partOfTriangle));
  output->GetCellData()->AddArray(idArray("InputCellId", cut.inputTriangleOfTriangle));
  output->GetPointData()->AddArray(idArray("OriginalPointId", cut.originalPoint));
  output->GetPointData()->AddArray(idArray("InputCellId", cut.inputTriangle));
  output->GetPointData()->AddArray(doubleArray("InputBarycentric", cut.inputBarycentric));
  output->GetPointData()->AddArray(idArray("UncutPointId", cut.uncutPoint));
  output->GetPointData()->AddArray(intArray("LandmarkId", cut.landmarkOfPoint));
  output->GetCellData()->SetActiveScalars("PartId");
  addPartTables(cut, landmarks, output->GetFieldData());
  addInputMesh(prepared, output->GetFieldData());
  fillPaths(cut, vtkPolyData::GetData(outputVector, 1));
}

void vtkDCPathCutter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "LandmarkFileName: " << (this->LandmarkFileName ? this->LandmarkFileName : "(none)")
     << "\n";
  os << indent << "Side: " << (this->Side == SOURCE ? "source" : "target") << "\n";
  os << indent
     << "GeodesicMethod: " << (this->GeodesicMethod == SMOOTH ? "smooth" : "edge Dijkstra") << "\n";
  os << indent << "AllowNonDiskParts: " << (this->AllowNonDiskParts ? "on" : "off") << "\n";
  os << indent << "FillHoles: " << (this->FillHoles ? "on" : "off") << "\n";
  os << indent << "Snap: " << this->Snap << "\n";
}
