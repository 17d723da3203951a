// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 13's figures: the real pairs whose parts hold protrusions (CGAL's
// cow, bull, man, homer and hand), and the quadruped suite cases, mapped
// without and with the automatic slits: folds (the aligned source's and the
// cage's), parts left to the common disk, the largest part stretch on each
// side, the round trip (source to target and back, over the source's
// bounding-box diagonal) or the ground-truth error, and the time.
//
// usage: BenchmarkSlits [small|full (default)]   (run through ctest's
// environment: DENSECORR_CGAL_MESHES, DENSECORR_TESTING_DATA, DENSECORR_DATA)
#include "DenseCorrTestData.h"

#include "densecorr/Geometry.h"
#include "densecorr/GroundTruth.h"
#include "densecorr/MapPair.h"
#include "densecorr/SuiteGenerator.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

struct Pair
{
  std::string name;
  TriangleMesh source;
  TriangleMesh target;
  LandmarkFile landmarks;
  const SuiteCase* truth = nullptr;
};

std::string bundledPath(const std::string& file)
{
  const char* data = std::getenv("DENSECORR_DATA");
  return std::string(data ? data : "Data") + "/" + file;
}

/// The mean distance from each source vertex to its image's image, over the
/// source's bounding-box diagonal.
double roundTrip(const Pair& pair, const MapResult& result)
{
  const auto& forward = result.source.map;
  const auto& backward = result.target.map;
  const double diagonal =
    (pair.source.points.colwise().maxCoeff() - pair.source.points.colwise().minCoeff()).norm();
  double sum = 0.0;
  for (int v = 0; v < pair.source.vertexCount(); ++v)
  {
    Eigen::RowVector3d back = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      const int corner = pair.target.triangles(forward.inputTriangle[v], k);
      back += forward.inputBarycentric(v, k) * backward.point.row(corner);
    }
    sum += (back - pair.source.points.row(v)).norm() / diagonal;
  }
  return sum / pair.source.vertexCount();
}

double groundTruthMean(const Pair& pair, const MapResult& result)
{
  std::vector<SurfacePoint> images(pair.source.vertexCount());
  for (int v = 0; v < pair.source.vertexCount(); ++v)
  {
    images[v].triangle = result.source.map.inputTriangle[v];
    images[v].barycentric = result.source.map.inputBarycentric.row(v).transpose();
  }
  return evaluateGroundTruth(pair.truth->target, images, pair.truth->truth).statistics.mean;
}

void report(const Pair& pair, bool slits)
{
  MapOptions options;
  options.automaticSlits = slits;
  const auto start = std::chrono::steady_clock::now();
  const MapResult result = mapPair(pair.source, pair.target, pair.landmarks, options);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SegmentedMesh& aligned = result.source.segmentation.mesh;
  const double error = pair.truth ? groundTruthMean(pair, result) : roundTrip(pair, result);
  std::printf("| %s | %s | %zu | %d | %d | %d | %.3g / %.3g | %s %.4f | %.1f |\n",
    pair.name.c_str(), slits ? "on" : "off", result.automaticSlits.size(),
    countFlipped(aligned.triangles, aligned.planar),
    static_cast<int>(result.cages.table.flipped.sum()),
    static_cast<int>(result.boundaryTransfer.source.commonDisk.sum()),
    aligned.partStretchL2.maxCoeff(), result.target.segmentation.mesh.partStretchL2.maxCoeff(),
    pair.truth ? "ground truth" : "round trip", error, seconds);
  std::fflush(stdout);
}
} // namespace

int main(int argc, char** argv)
{
  const bool small = argc > 1 && std::string(argv[1]) == "small";
  const auto testing = [](const std::string& name)
  { return readLandmarks(dt::testingDataPath(name + ".landmarks.json")); };
  std::vector<Pair> pairs{
    {"cow/bull, hooves and tail on the path", dt::cgalMesh("cow"), dt::cgalMesh("bull"),
      readLandmarks(bundledPath("cow_bull/cow_bull.landmarks.json"))},
    {"cow/bull, hooves only", dt::cgalMesh("cow"), dt::cgalMesh("bull"),
      testing("cow_bull_hooves")},
    {"cow/bull, hooves; tail, horns, ears inside", dt::cgalMesh("cow"), dt::cgalMesh("bull"),
      testing("cow_bull_horns")},
    {"cow/bull, sagittal; hooves, knees, horns, ears inside", dt::cgalMesh("cow"),
      dt::cgalMesh("bull"), testing("cow_bull_sagittal")},
    {"cow/bull, the sagittal landmarks round the hooves", dt::cgalMesh("cow"), dt::cgalMesh("bull"),
      testing("cow_bull_legs")},
    {"man/homer, wrists and ankles", dt::cgalMesh("man"), dt::cgalMesh("homer"),
      testing("man_homer")},
    {"man/homer, wrists and ankles, fingertips inside", dt::cgalMesh("man"), dt::cgalMesh("homer"),
      testing("man_homer_wrists_fingers")},
    {"man/homer, head, fingertips, toes", dt::cgalMesh("man"), dt::cgalMesh("homer"),
      testing("man_homer_extremities")},
    {"man/homer, wrists and ankles, every fingertip on an open path", dt::cgalMesh("man"),
      dt::cgalMesh("homer"), testing("man_homer_hands")},
    {"hand/hand, the middle fingertip on the path", dt::cgalMesh("hand"), dt::cgalMesh("hand"),
      testing("hand_fingertips")}};
  const std::vector<SuiteCase> suite = generateSuite(small ? SuiteSize::Small : SuiteSize::Full);
  for (const SuiteCase& c : suite)
  {
    if (c.name.rfind("quadruped", 0) == 0)
    {
      pairs.push_back({c.name, c.source, c.target, c.landmarks, &c});
    }
  }
  std::printf(
    "| pair | slits | added | flipped | cage folds | common disks | largest L2 "
    "(source / target) | error (mean) | seconds |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Pair& pair : pairs)
  {
    for (const bool slits : {false, true})
    {
      report(pair, slits);
    }
  }
  return 0;
}
