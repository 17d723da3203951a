// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/DeformByCages.h"

#include "densecorr/DiskTopology.h"

#include <map>
#include <set>

namespace densecorr
{

CageTable::CageTable(int parts)
  : interiorLandmarks(Indices::Zero(parts))
  , cageVertices(Indices::Zero(parts))
  , cageTriangles(Indices::Zero(parts))
  , cageSteinerVertices(Indices::Zero(parts))
  , splitTriangles(Indices::Zero(parts))
  , splitPoints(Indices::Zero(parts))
  , steps(Indices::Zero(parts))
  , flipped(Indices::Zero(parts))
  , converged(Indices::Ones(parts))
  , residualBefore(Eigen::VectorXd::Zero(parts))
  , residualAfter(Eigen::VectorXd::Zero(parts))
{
}

namespace
{
/// Landmark -> local vertex of the landmarks inside a part (not on its boundary).
std::map<int, int> interiorLandmarks(const Indices& landmark, const Triangles& triangles)
{
  const Indices loop = diskBoundaryLoop(triangles, static_cast<int>(landmark.size()));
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

void record(CageTable& table, int p, const CageResult& result, int partPoints)
{
  table.cageVertices[p] = result.cageVertices;
  table.cageTriangles[p] = result.cageTriangles;
  table.cageSteinerVertices[p] = result.cageSteinerVertices;
  table.splitTriangles[p] = result.splitTriangles;
  table.splitPoints[p] = static_cast<int>(result.uv.rows()) - partPoints;
  table.steps[p] = result.steps;
  table.flipped[p] = result.flipped;
  table.converged[p] = result.converged ? 1 : 0;
  table.residualBefore[p] = result.residualBefore;
  table.residualAfter[p] = result.residualAfter;
}

/// The source part's interior landmarks and where they must go: the same
/// landmarks in the target part's flattening.
struct LandmarkMotion
{
  std::vector<int> moving;
  Points2 destinations;
};

LandmarkMotion landmarkMotion(const SegmentedMesh& source, const PartIndex& sourcePart, int p,
  const SegmentedMesh& target, const PartIndex& targetPart, int q)
{
  const auto inSource =
    interiorLandmarks(sourcePart.gather(source.landmarkOfPoint), sourcePart.triangles);
  const auto inTarget =
    interiorLandmarks(targetPart.gather(target.landmarkOfPoint), targetPart.triangles);
  LandmarkMotion motion;
  motion.destinations.resize(static_cast<Eigen::Index>(inSource.size()), 2);
  for (const auto& [landmark, vertex] : inSource)
  {
    const auto partner = inTarget.find(landmark);
    if (partner == inTarget.end())
    {
      throw Error("landmark '" + source.landmarkNames[landmark] + "' is inside source part " +
        std::to_string(p) + " but on the boundary of target part " + std::to_string(q) +
        ": a landmark must be on the paths on both meshes or on neither");
    }
    motion.destinations.row(static_cast<Eigen::Index>(motion.moving.size())) =
      target.planar.row(targetPart.globalPoint[partner->second]);
    motion.moving.push_back(vertex);
  }
  return motion;
}

/// A part the deformer split, with its result.
struct SplitPart
{
  int part;
  CageResult result;
};

/// Appends the points that splitting added to the parts of `mesh`, each at
/// its place in the triangle it split: on the surface, in the plane (the
/// cage's result) and on the input mesh; they are no input point, no
/// landmark, and seam points of their own.
void appendSplitPoints(SegmentedMesh& mesh, const std::vector<PartIndex>& parts,
  const std::vector<std::vector<int>>& partTriangles, const std::vector<SplitPart>& splits,
  CageSplits& record)
{
  std::vector<int> cells;
  std::vector<Eigen::RowVector3d> weights;
  std::vector<Eigen::RowVector2d> planar;
  for (const auto& [p, result] : splits)
  {
    const auto own = static_cast<Eigen::Index>(parts[p].globalPoint.size());
    for (Eigen::Index a = 0; a < result.pointOrigin.size(); ++a)
    {
      cells.push_back(partTriangles[p][result.pointOrigin[a]]);
      weights.push_back(result.pointWeights.row(a));
      planar.push_back(result.uv.row(own + a));
    }
  }
  const int before = mesh.pointCount();
  const auto added = static_cast<int>(cells.size());
  const int uncutBase = mesh.uncutPoint.size() > 0 ? mesh.uncutPoint.maxCoeff() + 1 : 0;
  mesh.position.conservativeResize(before + added, 3);
  mesh.planar.conservativeResize(before + added, 2);
  for (Indices* ids :
    {&mesh.originalPoint, &mesh.inputTriangleOfPoint, &mesh.uncutPoint, &mesh.landmarkOfPoint})
  {
    ids->conservativeResize(before + added);
  }
  mesh.inputBarycentric.conservativeResize(before + added, 3);
  record.addedPointTriangle.resize(added);
  record.addedPointWeights.resize(added, 3);
  for (int a = 0; a < added; ++a)
  {
    const int v = before + a;
    const Eigen::Vector3i corners = mesh.triangles.row(cells[a]).transpose();
    Eigen::Vector3i cornerTriangles;
    Eigen::Matrix3d cornerWeights;
    Eigen::Vector3d image = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      cornerTriangles[k] = mesh.inputTriangleOfPoint[corners[k]];
      cornerWeights.row(k) = mesh.inputBarycentric.row(corners[k]);
      image += weights[a][k] * mesh.position.row(corners[k]).transpose();
    }
    const int inputCell = mesh.inputTriangleOfTriangle[cells[a]];
    mesh.position.row(v) = image.transpose();
    mesh.planar.row(v) = planar[a];
    mesh.originalPoint[v] = -1;
    mesh.landmarkOfPoint[v] = -1;
    mesh.uncutPoint[v] = uncutBase + a;
    mesh.inputTriangleOfPoint[v] = inputCell;
    mesh.inputBarycentric.row(v) = carryToInputTriangle(mesh.inputTriangles, mesh.position,
      inputCell, cornerTriangles, cornerWeights, weights[a].transpose(), image)
                                     .transpose();
    record.addedPointTriangle[a] = cells[a];
    record.addedPointWeights.row(a) = weights[a];
  }
}

/// Replaces each split triangle by its first piece and appends the others,
/// each with the part and input triangle of the triangle it came from.
void splitTriangles(SegmentedMesh& mesh, const std::vector<PartIndex>& parts,
  const std::vector<std::vector<int>>& partTriangles, const std::vector<SplitPart>& splits,
  int firstAdded, CageSplits& record)
{
  std::vector<int> origin(mesh.triangleCount());
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    origin[f] = f;
  }
  Triangles& triangles = mesh.triangles;
  int nextPoint = firstAdded;
  for (const auto& [p, result] : splits)
  {
    const auto own = static_cast<int>(parts[p].globalPoint.size());
    const auto global = [&, first = nextPoint](int local)
    { return local < own ? parts[p].globalPoint[local] : first + local - own; };
    for (Eigen::Index r = 0; r < result.triangles.rows(); ++r)
    {
      const int cell = partTriangles[p][result.triangleOrigin[r]];
      const bool inPlace = r < parts[p].triangles.rows();
      const auto row = inPlace ? cell : static_cast<int>(triangles.rows());
      if (!inPlace)
      {
        triangles.conservativeResize(row + 1, 3);
        origin.push_back(cell);
      }
      for (int k = 0; k < 3; ++k)
      {
        triangles(row, k) = global(result.triangles(r, k));
      }
    }
    nextPoint += static_cast<int>(result.uv.rows()) - own;
  }
  record.triangleOrigin =
    Eigen::Map<const Indices>(origin.data(), static_cast<Eigen::Index>(origin.size()));
  Indices part(triangles.rows()), input(triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    part[f] = mesh.partOfTriangle[origin[f]];
    input[f] = mesh.inputTriangleOfTriangle[origin[f]];
  }
  mesh.partOfTriangle = std::move(part);
  mesh.inputTriangleOfTriangle = std::move(input);
}

CageResult deformPart(const SegmentedMesh& source, const PartIndex& part, int p,
  const LandmarkMotion& motion, const CageOptions& options)
{
  const Points2 uv = part.gather(source.planar);
  try
  {
    return deformByCage(part.triangles, uv,
      diskBoundaryLoop(part.triangles, static_cast<int>(uv.rows())),
      Eigen::Map<const Indices>(
        motion.moving.data(), static_cast<Eigen::Index>(motion.moving.size())),
      motion.destinations, options);
  }
  catch (const Error& error)
  {
    throw Error("source part " + std::to_string(p) + ": " + error.what());
  }
}
} // namespace

DeformByCagesResult deformByCages(SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const CageOptions& options)
{
  const auto partTriangles = trianglesOfParts(source.partOfTriangle, "source");
  const std::vector<PartIndex> sourceParts =
    indexParts(source.triangles, source.pointCount(), partTriangles);
  const auto targetParts = indexParts(target, "target");
  const int parts = static_cast<int>(sourceParts.size());
  DeformByCagesResult outcome{CageTable(parts), {}, {}};
  std::vector<SplitPart> splits;
  for (int p = 0; p < parts; ++p)
  {
    if (options.progress)
    {
      options.progress(static_cast<double>(p) / parts);
    }
    const int q = pairing.targetOfSource[p];
    const auto motion = landmarkMotion(source, sourceParts[p], p, target, targetParts[q], q);
    outcome.table.interiorLandmarks[p] = static_cast<int>(motion.moving.size());
    if (motion.moving.empty())
    {
      continue;
    }
    CageOptions partOptions = options;
    partOptions.progress = [&options, p, parts](double fraction)
    {
      if (options.progress)
      {
        options.progress((p + fraction) / parts);
      }
    };
    CageResult result = deformPart(source, sourceParts[p], p, motion, partOptions);
    const int partPoints = static_cast<int>(sourceParts[p].globalPoint.size());
    sourceParts[p].scatter(Points2(result.uv.topRows(partPoints)), source.planar);
    record(outcome.table, p, result, partPoints);
    if (!result.converged)
    {
      outcome.warnings.push_back("source part " + std::to_string(p) +
        ": the cage could not carry every landmark without folding " +
        std::to_string(result.flipped) + " triangles");
    }
    if (result.uv.rows() > partPoints)
    {
      splits.push_back({p, std::move(result)});
    }
  }
  if (!splits.empty())
  {
    const int before = source.pointCount();
    appendSplitPoints(source, sourceParts, partTriangles, splits, outcome.splits);
    splitTriangles(source, sourceParts, partTriangles, splits, before, outcome.splits);
  }
  return outcome;
}

} // namespace densecorr
