// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/RefineMaps.h"

#include "GatheredPart.h"

#include "densecorr/Parallel.h"

#include <chrono>

namespace densecorr
{
namespace
{
/// Each part's per-triangle figures written into the whole mesh's rows.
TriangleDistortion wholeMesh(const std::vector<TriangleDistortion>& partFigures,
  const std::vector<std::vector<int>>& partTriangles, Eigen::Index triangles)
{
  TriangleDistortion whole{Eigen::VectorXd::Zero(triangles), Eigen::VectorXd::Zero(triangles),
    Eigen::VectorXd::Zero(triangles), Eigen::VectorXd::Ones(triangles)};
  for (std::size_t p = 0; p < partFigures.size(); ++p)
  {
    for (std::size_t r = 0; r < partTriangles[p].size(); ++r)
    {
      const int f = partTriangles[p][r];
      const auto local = static_cast<Eigen::Index>(r);
      whole.area[f] = partFigures[p].area[local];
      whole.energy[f] = partFigures[p].energy[local];
      whole.logAreaScale[f] = partFigures[p].logAreaScale[local];
      whole.conformal[f] = partFigures[p].conformal[local];
    }
  }
  return whole;
}

PartRefinement record(const MapRefinementResult& result, double seconds)
{
  PartRefinement part;
  part.refined = result.skipped.empty();
  part.skipped = result.skipped;
  part.iterations = result.iterations;
  part.seconds = seconds;
  part.before = result.before.summary();
  part.after = result.after.summary();
  return part;
}
} // namespace

RefineMapsResult refineMaps(SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const MapRefinementOptions& options)
{
  const auto partTriangles = trianglesOfParts(source.partOfTriangle, "source");
  const auto sourceParts = indexParts(source.triangles, source.pointCount(), partTriangles);
  const auto targetParts = indexParts(target, "target");
  const int parts = static_cast<int>(sourceParts.size());
  std::vector<MapRefinementResult> results(parts);
  std::vector<double> seconds(parts);
  parallelForParts(
    parts,
    [&](int p, const std::function<void(double)>& partProgress)
    {
      const auto start = std::chrono::steady_clock::now();
      const int q = pairing.targetOfSource[p];
      const GatheredPart from(source, sourceParts[p]);
      const GatheredPart onto(target, targetParts[q]);
      MapRefinementOptions partOptions = options;
      partOptions.progress = partProgress;
      try
      {
        results[p] = refineMap(from.view(), onto.view(), partOptions);
      }
      catch (const Error& error)
      {
        throw Error("source part " + std::to_string(p) + ": " + error.what());
      }
      seconds[p] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    },
    options.progress);
  RefineMapsResult outcome;
  std::vector<TriangleDistortion> before, after;
  for (int p = 0; p < parts; ++p)
  {
    sourceParts[p].scatter(results[p].uv, source.planar);
    outcome.parts.push_back(record(results[p], seconds[p]));
    if (results[p].skippedForFolds)
    {
      outcome.warnings.push_back(
        "source part " + std::to_string(p) + " is not refined: " + results[p].skipped);
    }
    before.push_back(std::move(results[p].before));
    after.push_back(std::move(results[p].after));
  }
  outcome.before = wholeMesh(before, partTriangles, source.triangleCount());
  outcome.after = wholeMesh(after, partTriangles, source.triangleCount());
  return outcome;
}

} // namespace densecorr
