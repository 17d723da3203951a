// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 14's figures: the suite mapped without and with the map refinement
// (stage 4b), each case's ground-truth error, the map's distortion, folds
// and the refinement's time against the flattening's.
//
// usage: BenchmarkMapRefinement [small|full (default)]
#include "densecorr/Geometry.h"
#include "densecorr/GroundTruth.h"
#include "densecorr/MapPair.h"
#include "densecorr/SuiteGenerator.h"

#include <cstdio>
#include <string>

namespace
{
using namespace densecorr;

std::vector<SurfacePoint> images(const MapResult& result, int vertices)
{
  std::vector<SurfacePoint> mapped(vertices);
  for (int v = 0; v < vertices; ++v)
  {
    mapped[v].triangle = result.source.map.inputTriangle[v];
    mapped[v].barycentric = result.source.map.inputBarycentric.row(v).transpose();
  }
  return mapped;
}

void report(const SuiteCase& c, bool refine)
{
  MapOptions options;
  options.refine = refine;
  const MapResult result = mapPair(c.source, c.target, c.landmarks, options);
  const auto evaluation =
    evaluateGroundTruth(c.target, images(result, c.source.vertexCount()), c.truth);
  const SegmentedMesh& aligned = result.source.segmentation.mesh;
  const auto seconds = [&](MapStage stage) { return result.seconds[static_cast<int>(stage)]; };
  int iterations = 0;
  for (const auto& part : result.refinement.parts)
  {
    iterations += part.iterations;
  }
  const MapDistortion after = refine ? result.refinement.after.summary() : MapDistortion{};
  const MapDistortion before = refine ? result.refinement.before.summary() : MapDistortion{};
  std::printf("| %s | %s | %.4f / %.4f | %d | %.3f -> %.3f | %.3f -> %.3f | %.2f -> %.2f | %d | "
              "%.2f | %.2f |\n",
    c.name.c_str(), refine ? "on" : "off", evaluation.statistics.mean, evaluation.statistics.p90,
    countFlipped(aligned.triangles, aligned.planar), before.areaMean, after.areaMean,
    before.conformalMean, after.conformalMean, before.energy, after.energy, iterations,
    seconds(MapStage::MapRefinement),
    seconds(MapStage::FlattenSource) + seconds(MapStage::FlattenTarget));
  std::fflush(stdout);
}
} // namespace

int main(int argc, char** argv)
{
  const bool small = argc > 1 && std::string(argv[1]) == "small";
  std::printf("| case | refine | ground truth mean / p90 | flipped | area distortion | conformal "
              "distortion | energy | iterations | refine s | flatten s |\n|---|---|---|---|---|---|"
              "---|---|---|---|\n");
  for (const SuiteCase& c : generateSuite(small ? SuiteSize::Small : SuiteSize::Full))
  {
    report(c, false);
    report(c, true);
  }
  return 0;
}
