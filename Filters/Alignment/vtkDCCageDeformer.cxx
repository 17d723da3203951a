// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCCageDeformer.h"

#include "vtkDCFlatPair.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/CageDeformer.h"
#include "densecorr/CorrespondenceMap.h"
#include "densecorr/DiskTopology.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <map>
#include <set>

vtkStandardNewMacro(vtkDCCageDeformer);

namespace
{
using densecorr::Indices;

/// Landmark -> local vertex of the landmarks inside a part (not on its boundary).
std::map<int, int> interiorLandmarks(const Indices& landmark, const densecorr::Triangles& triangles)
{
  const Indices loop = densecorr::diskBoundaryLoop(triangles, static_cast<int>(landmark.size()));
  const std::set<int> onBoundary(loop.data(), loop.data() + loop.size());
  std::map<int, int> inside;
  for (Eigen::Index v = 0; v < landmark.size(); ++v)
  {
    if (landmark[v] >= 0 && !onBoundary.count(static_cast<int>(v)))
    {
      inside[landmark[v]] = static_cast<int>(v);
    }
  }
  return inside;
}

struct CageTable
{
  explicit CageTable(Eigen::Index parts)
    : landmarks(Indices::Zero(parts))
    , vertices(Indices::Zero(parts))
    , triangles(Indices::Zero(parts))
    , steiner(Indices::Zero(parts))
    , split(Indices::Zero(parts))
    , added(Indices::Zero(parts))
    , steps(Indices::Zero(parts))
    , flipped(Indices::Zero(parts))
    , converged(Indices::Ones(parts))
    , before(Eigen::VectorXd::Zero(parts))
    , after(Eigen::VectorXd::Zero(parts))
  {
  }
  Indices landmarks, vertices, triangles, steiner, split, added, steps, flipped, converged;
  Eigen::VectorXd before, after;

  void record(int p, const densecorr::CageResult& result, int partPoints)
  {
    vertices[p] = result.cageVertices;
    triangles[p] = result.cageTriangles;
    steiner[p] = result.cageSteinerVertices;
    split[p] = result.splitTriangles;
    added[p] = static_cast<int>(result.uv.rows()) - partPoints;
    steps[p] = result.steps;
    flipped[p] = result.flipped;
    converged[p] = result.converged ? 1 : 0;
    before[p] = result.residualBefore;
    after[p] = result.residualAfter;
  }

  void store(vtkFieldData* field) const
  {
    field->AddArray(densecorr::vtk::intArray("PartInteriorLandmarks", landmarks));
    field->AddArray(densecorr::vtk::intArray("PartCageVertices", vertices));
    field->AddArray(densecorr::vtk::intArray("PartCageTriangles", triangles));
    field->AddArray(densecorr::vtk::intArray("PartCageSteinerVertices", steiner));
    field->AddArray(densecorr::vtk::intArray("PartCageSplitTriangles", split));
    field->AddArray(densecorr::vtk::intArray("PartCageSplitPoints", added));
    field->AddArray(densecorr::vtk::intArray("PartCageSteps", steps));
    field->AddArray(densecorr::vtk::intArray("PartCageFlipped", flipped));
    field->AddArray(densecorr::vtk::intArray("PartCageConverged", converged));
    field->AddArray(densecorr::vtk::doubleArray("PartLandmarkResidualBefore", before));
    field->AddArray(densecorr::vtk::doubleArray("PartLandmarkResidualAfter", after));
  }
};

/// A part the deformer split, with its result.
struct SplitPart
{
  int part;
  densecorr::CageResult result;
};

densecorr::Triangles inputTriangles(vtkPolyData* mesh)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray("InputTriangles");
  if (!array || array->GetNumberOfComponents() != 3)
  {
    throw densecorr::Error("source: has no field array 'InputTriangles' (3 components); run the "
                           "path cutter (vtkDCPathCutter) first");
  }
  return densecorr::vtk::toTriangles(array);
}

/// Sets the cutter's point arrays of added point `id`, which lies in cell
/// `cell` with weights `weights` on its corners, as the cutter sets them for
/// the points it adds: no input point, no landmark, an uncut id of its own,
/// and its input location composed through the cell's corners.
void setCutterArrays(vtkPolyData* output, vtkIdType id, vtkIdType cell, const vtkIdType* corners,
  const Eigen::Vector3d& weights, vtkIdType uncutId, const densecorr::Triangles& input,
  const densecorr::Points& positions)
{
  vtkPointData* points = output->GetPointData();
  for (const char* name : {"OriginalPointId", "LandmarkId"})
  {
    if (vtkDataArray* array = points->GetArray(name))
    {
      array->SetTuple1(id, -1);
    }
  }
  if (vtkDataArray* uncut = points->GetArray("UncutPointId"))
  {
    uncut->SetTuple1(id, static_cast<double>(uncutId));
  }
  vtkDataArray* cellOf = points->GetArray("InputCellId");
  vtkDataArray* barycentric = points->GetArray("InputBarycentric");
  vtkDataArray* cellInput = output->GetCellData()->GetArray("InputCellId");
  if (!cellOf || !barycentric || !cellInput)
  {
    return;
  }
  Eigen::Vector3i cornerTriangles;
  Eigen::Matrix3d cornerWeights;
  Eigen::Vector3d image = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    cornerTriangles[k] = static_cast<int>(cellOf->GetComponent(corners[k], 0));
    for (int j = 0; j < 3; ++j)
    {
      cornerWeights(k, j) = barycentric->GetComponent(corners[k], j);
    }
    image += weights[k] * positions.row(corners[k]).transpose();
  }
  const int inputCell = static_cast<int>(cellInput->GetComponent(cell, 0));
  const Eigen::Vector3d carried = densecorr::carryToInputTriangle(
    input, positions, inputCell, cornerTriangles, cornerWeights, weights, image);
  cellOf->SetTuple1(id, inputCell);
  barycentric->SetTuple3(id, carried[0], carried[1], carried[2]);
}

/// The source with its split parts: each split triangle's cell holds its
/// first piece and the other pieces are appended (with the cell's data); the
/// added points are appended after the mesh's own, with every point array
/// interpolated at their place in their cell, and the cutter's arrays set
/// as for the points the cut added.
vtkSmartPointer<vtkPolyData> withSplits(
  const densecorr::vtk::FlatSide& side, densecorr::Points2 uv, const std::vector<SplitPart>& splits)
{
  const auto cellsOfPart = densecorr::vtk::trianglesOfParts(side.mesh);
  densecorr::Triangles triangles = side.triangles.triangles;
  std::vector<vtkIdType> cellOrigin(triangles.rows());
  for (Eigen::Index c = 0; c < triangles.rows(); ++c)
  {
    cellOrigin[c] = c;
  }
  struct Added
  {
    vtkIdType cell;
    vtkIdType corners[3];
    Eigen::Vector3d weights;
  };
  std::vector<Added> added;
  for (const auto& [p, result] : splits)
  {
    const auto& part = side.parts[p];
    const auto own = static_cast<Eigen::Index>(part.globalPoint.size());
    const auto first = static_cast<int>(uv.rows());
    uv.conservativeResize(first + result.uv.rows() - own, 2);
    uv.bottomRows(result.uv.rows() - own) = result.uv.bottomRows(result.uv.rows() - own);
    const auto global = [&](int local)
    { return local < own ? part.globalPoint[local] : first + local - static_cast<int>(own); };
    for (Eigen::Index a = 0; a < result.pointOrigin.size(); ++a)
    {
      const vtkIdType cell = cellsOfPart[p][result.pointOrigin[a]];
      Added point{cell, {}, result.pointWeights.row(a).transpose()};
      for (int k = 0; k < 3; ++k)
      {
        point.corners[k] = side.triangles.triangles(cell, k);
      }
      added.push_back(point);
    }
    for (Eigen::Index r = 0; r < result.triangles.rows(); ++r)
    {
      const int cell = cellsOfPart[p][result.triangleOrigin[r]];
      const bool inPlace = r < part.triangles.rows();
      const Eigen::Index row = inPlace ? cell : triangles.rows();
      if (!inPlace)
      {
        triangles.conservativeResize(row + 1, 3);
        cellOrigin.push_back(cell);
      }
      for (int k = 0; k < 3; ++k)
      {
        triangles(row, k) = global(result.triangles(r, k));
      }
    }
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->GetFieldData()->ShallowCopy(side.mesh->GetFieldData());
  densecorr::vtk::setPlanarPoints(output, uv);
  vtkNew<vtkCellArray> polys;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = {triangles(f, 0), triangles(f, 1), triangles(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
  vtkCellData* cellsIn = side.mesh->GetCellData();
  output->GetCellData()->CopyAllocate(cellsIn, triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    output->GetCellData()->CopyData(cellsIn, cellOrigin[f], f);
  }
  vtkPointData* pointsIn = side.mesh->GetPointData();
  const vtkIdType own = side.mesh->GetNumberOfPoints();
  // CopyAllocate, not InterpolateAllocate, which leaves out the integer id
  // arrays (OriginalPointId, InputCellId, UncutPointId) that later stages
  // need; setCutterArrays sets those of the added points.
  output->GetPointData()->CopyAllocate(pointsIn, uv.rows());
  for (vtkIdType v = 0; v < own; ++v)
  {
    output->GetPointData()->CopyData(pointsIn, v, v);
  }
  vtkDataArray* uncut = pointsIn->GetArray("UncutPointId");
  const vtkIdType uncutBase = uncut ? static_cast<vtkIdType>(uncut->GetRange(0)[1]) + 1 : 0;
  const auto input = inputTriangles(side.mesh);
  vtkNew<vtkIdList> corners;
  corners->SetNumberOfIds(3);
  for (std::size_t a = 0; a < added.size(); ++a)
  {
    const vtkIdType id = own + static_cast<vtkIdType>(a);
    for (int k = 0; k < 3; ++k)
    {
      corners->SetId(k, added[a].corners[k]);
    }
    output->GetPointData()->InterpolatePoint(pointsIn, id, corners, added[a].weights.data());
    setCutterArrays(output, id, added[a].cell, added[a].corners, added[a].weights,
      uncutBase + static_cast<vtkIdType>(a), input, side.positions);
  }
  return output;
}
} // namespace

void vtkDCCageDeformer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto pair = densecorr::vtk::readFlatPair(
    vtkPolyData::GetData(inputVector[0], 0), vtkPolyData::GetData(inputVector[1], 0));
  densecorr::Points2 sourceUV = pair.source.uv;
  const int parts = static_cast<int>(pair.source.parts.size());
  CageTable table(parts);
  std::vector<SplitPart> splits;
  for (int p = 0; p < parts; ++p)
  {
    this->CheckAbortOrThrow();
    const int q = pair.pairing.targetOfSource[p];
    const auto& sourcePart = pair.source.parts[p];
    const auto& targetPart = pair.target.parts[q];
    const Indices sourceLandmarks = sourcePart.gather(pair.source.landmark);
    const Indices targetLandmarks = targetPart.gather(pair.target.landmark);
    const auto inSource = interiorLandmarks(sourceLandmarks, sourcePart.triangles);
    const auto inTarget = interiorLandmarks(targetLandmarks, targetPart.triangles);
    std::vector<int> moving;
    std::vector<Eigen::RowVector2d> destinations;
    for (const auto& [landmark, vertex] : inSource)
    {
      const auto partner = inTarget.find(landmark);
      if (partner == inTarget.end())
      {
        throw densecorr::Error("landmark '" + pair.landmarkNames[landmark] +
          "' is inside source part " + std::to_string(p) + " but on the boundary of target part " +
          std::to_string(q) + ": a landmark must be on the paths on both meshes or on neither");
      }
      moving.push_back(vertex);
      destinations.push_back(pair.target.uv.row(targetPart.globalPoint[partner->second]));
    }
    table.landmarks[p] = static_cast<int>(moving.size());
    if (moving.empty())
    {
      continue;
    }
    const densecorr::Points2 uv = sourcePart.gather(sourceUV);
    densecorr::Points2 targets(static_cast<Eigen::Index>(destinations.size()), 2);
    for (std::size_t l = 0; l < destinations.size(); ++l)
    {
      targets.row(static_cast<Eigen::Index>(l)) = destinations[l];
    }
    densecorr::CageOptions options;
    options.maxSteps = this->MaximumSteps;
    options.progress =
      this->ProgressRange(static_cast<double>(p) / parts, static_cast<double>(p + 1) / parts);
    densecorr::CageResult result;
    try
    {
      result = densecorr::deformByCage(sourcePart.triangles, uv,
        densecorr::diskBoundaryLoop(sourcePart.triangles, static_cast<int>(uv.rows())),
        Eigen::Map<const Indices>(moving.data(), static_cast<Eigen::Index>(moving.size())), targets,
        options);
    }
    catch (const densecorr::Error& error)
    {
      throw densecorr::Error("source part " + std::to_string(p) + ": " + error.what());
    }
    const int partPoints = static_cast<int>(uv.rows());
    sourcePart.scatter(densecorr::Points2(result.uv.topRows(partPoints)), sourceUV);
    table.record(p, result, partPoints);
    if (!result.converged)
    {
      vtkWarningMacro(<< "source part " << p
                      << ": the cage could not carry every landmark without folding "
                      << result.flipped << " triangles");
    }
    if (result.uv.rows() > partPoints)
    {
      splits.push_back({p, std::move(result)});
    }
  }
  auto source = splits.empty() ? densecorr::vtk::withPlanarPoints(pair.source, sourceUV)
                               : withSplits(pair.source, sourceUV, splits);
  table.store(source->GetFieldData());
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(source);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(pair.target.mesh);
}

void vtkDCCageDeformer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
}
