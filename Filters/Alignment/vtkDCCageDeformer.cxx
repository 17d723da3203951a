// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCCageDeformer.h"

#include "vtkDCFlatPair.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/CageDeformer.h"
#include "densecorr/DiskTopology.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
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
    , triangles(Indices::Zero(parts))
    , steps(Indices::Zero(parts))
    , flipped(Indices::Zero(parts))
    , converged(Indices::Ones(parts))
    , before(Eigen::VectorXd::Zero(parts))
    , after(Eigen::VectorXd::Zero(parts))
  {
  }
  Indices landmarks, triangles, steps, flipped, converged;
  Eigen::VectorXd before, after;

  void store(vtkFieldData* field) const
  {
    field->AddArray(densecorr::vtk::intArray("PartInteriorLandmarks", landmarks));
    field->AddArray(densecorr::vtk::intArray("PartCageTriangles", triangles));
    field->AddArray(densecorr::vtk::intArray("PartCageSteps", steps));
    field->AddArray(densecorr::vtk::intArray("PartCageFlipped", flipped));
    field->AddArray(densecorr::vtk::intArray("PartCageConverged", converged));
    field->AddArray(densecorr::vtk::doubleArray("PartLandmarkResidualBefore", before));
    field->AddArray(densecorr::vtk::doubleArray("PartLandmarkResidualAfter", after));
  }
};
} // namespace

void vtkDCCageDeformer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto pair = densecorr::vtk::readFlatPair(
    vtkPolyData::GetData(inputVector[0], 0), vtkPolyData::GetData(inputVector[1], 0));
  densecorr::Points2 sourceUV = pair.source.uv;
  const int parts = static_cast<int>(pair.source.parts.size());
  CageTable table(parts);
  for (int p = 0; p < parts; ++p)
  {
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
    sourcePart.scatter(result.uv, sourceUV);
    table.triangles[p] = result.cageTriangles;
    table.steps[p] = result.steps;
    table.flipped[p] = result.flipped;
    table.converged[p] = result.converged ? 1 : 0;
    table.before[p] = result.residualBefore;
    table.after[p] = result.residualAfter;
    if (!result.converged)
    {
      vtkWarningMacro(<< "source part " << p
                      << ": the cage could not carry every landmark without folding "
                      << result.flipped << " triangles");
    }
  }
  auto source = densecorr::vtk::withPlanarPoints(pair.source, sourceUV);
  table.store(source->GetFieldData());
  vtkPolyData::GetData(outputVector, 0)->ShallowCopy(source);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(pair.target.mesh);
}

void vtkDCCageDeformer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
}
