// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCCorrespondenceExtractor.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSegmentedMesh.h"

#include "densecorr/CorrespondenceMap.h"
#include "densecorr/PartPairing.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <string>
#include <utility>

vtkStandardNewMacro(vtkDCCorrespondenceExtractor);

namespace
{
using densecorr::Error;

constexpr const char* cutter = "the path cutter (vtkDCPathCutter)";
constexpr const char* flattener = "the ABF flattener (vtkDCABFFlattener)";

vtkDataArray* requiredArray(vtkFieldData* data, const char* kind, const char* name, int components,
  const std::string& what, const char* stage)
{
  vtkDataArray* array = data->GetArray(name);
  if (!array)
  {
    throw Error(what + ": has no " + kind + " array '" + name + "'; run " + stage + " first");
  }
  if (array->GetNumberOfComponents() != components)
  {
    throw Error(what + ": the " + kind + " array '" + name + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components, expected " +
      std::to_string(components));
  }
  return array;
}

template <typename Matrix>
Matrix rowsOf(vtkDataArray* array)
{
  Matrix values(array->GetNumberOfTuples(), array->GetNumberOfComponents());
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < array->GetNumberOfComponents(); ++k)
    {
      values(i, k) = static_cast<typename Matrix::Scalar>(array->GetComponent(i, k));
    }
  }
  return values;
}

/// One aligned side and the size of its input mesh.
struct AlignedInput
{
  densecorr::AlignedMesh mesh;
  /// Points of the mesh that was cut (the input and its hole patches).
  vtkIdType inputPoints = 0;
  /// Points of the input itself, before the hole patches' (whose triangles
  /// start at mesh.patchStart).
  vtkIdType ownPoints = 0;
};

AlignedInput readAligned(vtkPolyData* polyData, const std::string& side)
{
  const std::string what = side + " mesh";
  if (polyData->GetNumberOfCells() != polyData->GetNumberOfPolys())
  {
    throw Error(what +
      ": holds vertices, lines or strips; expected the triangles of a "
      "flattened segmented mesh");
  }
  const densecorr::TriangleMesh planar = densecorr::vtk::toTriangleMesh(polyData, what);
  vtkCellData* cells = polyData->GetCellData();
  vtkPointData* points = polyData->GetPointData();
  vtkFieldData* field = polyData->GetFieldData();
  AlignedInput input;
  densecorr::AlignedMesh& mesh = input.mesh;
  mesh.planar = planar.points.leftCols<2>();
  mesh.triangles = planar.triangles;
  mesh.partOfTriangle =
    densecorr::vtk::toIndices(requiredArray(cells, "cell", "PartId", 1, what, cutter));
  mesh.inputTriangleOfTriangle =
    densecorr::vtk::toIndices(requiredArray(cells, "cell", "InputCellId", 1, what, cutter));
  mesh.position =
    rowsOf<densecorr::Points>(requiredArray(points, "point", "Position3D", 3, what, flattener));
  mesh.inputTriangleOfPoint =
    densecorr::vtk::toIndices(requiredArray(points, "point", "InputCellId", 1, what, cutter));
  mesh.inputBarycentric =
    rowsOf<densecorr::Points>(requiredArray(points, "point", "InputBarycentric", 3, what, cutter));
  mesh.landmarkOfPoint =
    densecorr::vtk::toIndices(requiredArray(points, "point", "LandmarkId", 1, what, cutter));
  mesh.inputTriangles =
    densecorr::vtk::toTriangles(requiredArray(field, "field", "InputTriangles", 3, what, cutter));
  vtkDataArray* count = requiredArray(field, "field", "InputPointCount", 1, what, cutter);
  input.inputPoints =
    count->GetNumberOfTuples() == 1 ? static_cast<vtkIdType>(count->GetComponent(0, 0)) : 0;
  if (input.inputPoints < 1 || input.inputPoints > polyData->GetNumberOfPoints())
  {
    throw Error(what + ": InputPointCount must be one value between 1 and the " +
      std::to_string(polyData->GetNumberOfPoints()) + " points of the mesh");
  }
  if (mesh.inputTriangles.size() > 0 &&
    (mesh.inputTriangles.minCoeff() < 0 || mesh.inputTriangles.maxCoeff() >= input.inputPoints))
  {
    throw Error(what + ": InputTriangles uses a point beyond the InputPointCount input points");
  }
  input.ownPoints = input.inputPoints;
  mesh.patchStart = static_cast<int>(mesh.inputTriangles.rows());
  if (vtkDataArray* start = field->GetArray("HoleFillStart"))
  {
    input.ownPoints = static_cast<vtkIdType>(start->GetComponent(0, 0));
    mesh.patchStart = static_cast<int>(start->GetComponent(0, 1));
    if (start->GetNumberOfComponents() != 2 || start->GetNumberOfTuples() != 1 ||
      input.ownPoints < 1 || input.ownPoints > input.inputPoints || mesh.patchStart < 1 ||
      mesh.patchStart > mesh.inputTriangles.rows())
    {
      throw Error(what + ": HoleFillStart must be one tuple (points, triangles) within the " +
        "input's InputPointCount and InputTriangles");
    }
  }
  return input;
}

vtkSmartPointer<vtkIdTypeArray> countArray(const char* name, int value)
{
  return densecorr::vtk::idArray(name, densecorr::Indices::Constant(1, value));
}

/// The input mesh of `side` with the map of its points to the `other` side.
void fillOutput(const AlignedInput& side, const densecorr::PointMap& map, const std::string& other,
  vtkPolyData* output)
{
  const Eigen::Index n = side.ownPoints;
  densecorr::TriangleMesh input;
  input.points = side.mesh.position.topRows(n);
  input.triangles = side.mesh.inputTriangles.topRows(side.mesh.patchStart);
  output->ShallowCopy(densecorr::vtk::toPolyData(input));
  vtkPointData* points = output->GetPointData();
  points->AddArray(densecorr::vtk::idArray((other + "CellId").c_str(), map.inputTriangle.head(n)));
  points->AddArray(
    densecorr::vtk::doubleArray((other + "Barycentric").c_str(), map.inputBarycentric.topRows(n)));
  points->AddArray(densecorr::vtk::doubleArray((other + "Point").c_str(), map.point.topRows(n)));
  vtkFieldData* field = output->GetFieldData();
  field->AddArray(countArray("LocatedPointCount", map.locatedCount));
  field->AddArray(countArray("LandmarkPointCount", map.landmarkCount));
  field->AddArray(countArray("ClosestPointCount", map.closestCount));
  field->AddArray(countArray("BoundaryPointCount", map.boundaryCount));
  field->AddArray(countArray("OffPatchPointCount", map.offPatchCount));
  field->AddArray(densecorr::vtk::doubleArray(
    "MaxOutsideDistance", Eigen::VectorXd::Constant(1, map.maxOutsideDistance)));
}
} // namespace

void vtkDCCorrespondenceExtractor::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* sourceData = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* targetData = vtkPolyData::GetData(inputVector[1], 0);
  const AlignedInput source = readAligned(sourceData, "source");
  const AlignedInput target = readAligned(targetData, "target");
  const auto names = densecorr::vtk::landmarkNames(sourceData, "source mesh");
  if (densecorr::vtk::landmarkNames(targetData, "target mesh") != names)
  {
    throw Error("the source and target meshes were cut with different landmarks (their "
                "LandmarkNames differ): cut both with the same landmark file");
  }
  const auto pairing =
    densecorr::pairParts(densecorr::vtk::partLandmarkSets(sourceData, "source mesh"),
      densecorr::vtk::partLandmarkSets(targetData, "target mesh"), names);
  this->UpdateProgress(0.05);
  this->CheckAbortOrThrow();

  densecorr::CorrespondenceOptions options;
  options.outsideTolerance = this->OutsideTolerance;
  options.landmarkNames = names;
  options.progress = this->ProgressRange(0.05, 0.95);
  const auto map = densecorr::extractCorrespondence(source.mesh, target.mesh, pairing, options);
  fillOutput(source, map.sourceToTarget, "Target", vtkPolyData::GetData(outputVector, 0));
  fillOutput(target, map.targetToSource, "Source", vtkPolyData::GetData(outputVector, 1));
  for (const auto& [side, points] :
    {std::pair{"source", &map.sourceToTarget}, std::pair{"target", &map.targetToSource}})
  {
    // Farther out than round-off: a fold that the alignment left (and reported).
    if (points->maxOutsideDistance > 1e-6)
    {
      vtkWarningMacro(<< points->closestCount << " " << side
                      << " points fell outside their partner parts, up to "
                      << points->maxOutsideDistance
                      << " of a part's size, and map to the closest triangle");
    }
  }
}

void vtkDCCorrespondenceExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutsideTolerance: " << this->OutsideTolerance << "\n";
}
