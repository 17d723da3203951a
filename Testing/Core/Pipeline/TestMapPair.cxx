// SPDX-License-Identifier: GPL-3.0-or-later
// The whole job in Core, without VTK: a real pair of CGAL's meshes.
#include "DenseCorrTestData.h"

#include "densecorr/GroundTruth.h"
#include "densecorr/MapPair.h"
#include "densecorr/SuiteGenerator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

double diagonal(const TriangleMesh& mesh)
{
  return (mesh.points.colwise().maxCoeff() - mesh.points.colwise().minCoeff()).norm();
}

struct BearPair
{
  TriangleMesh source = dt::cgalMesh("bear");
  TriangleMesh target = dt::cgalMesh("bear_bis");
  LandmarkFile landmarks = readLandmarks(dt::testingDataPath("bear_bear_bis.landmarks.json"));
};

/// One run shared by the tests that only read its result.
const MapResult& bearMap()
{
  static const BearPair pair;
  static const MapResult result = mapPair(pair.source, pair.target, pair.landmarks);
  return result;
}

TEST(MapPair, EveryInputPointOfBothSidesMapsOntoATriangleOfTheOther)
{
  const BearPair pair;
  const MapResult& result = bearMap();
  for (const auto* side : {&result.source, &result.target})
  {
    const SegmentedMesh& mesh = side->segmentation.mesh;
    const int otherTriangles = (side == &result.source ? pair.target : pair.source).triangleCount();
    ASSERT_EQ(mesh.ownPoints,
      side == &result.source ? pair.source.vertexCount() : pair.target.vertexCount());
    for (int v = 0; v < mesh.ownPoints; ++v)
    {
      ASSERT_NE(side->map.rule[v], MappingRule::Unmapped) << "point " << v;
      ASSERT_GE(side->map.inputTriangle[v], 0);
      ASSERT_LT(side->map.inputTriangle[v], otherTriangles);
      ASSERT_GE(side->map.inputBarycentric.row(v).minCoeff(), -1e-12);
      ASSERT_NEAR(side->map.inputBarycentric.row(v).sum(), 1.0, 1e-9);
    }
  }
}

TEST(MapPair, LandmarksLandOnTheirPartners)
{
  const BearPair pair;
  const MapResult& result = bearMap();
  const SegmentedMesh& source = result.source.segmentation.mesh;
  const SegmentedMesh& target = result.target.segmentation.mesh;
  const double tolerance = 1e-9 * diagonal(pair.target);
  int checked = 0;
  for (int v = 0; v < source.pointCount(); ++v)
  {
    const int landmark = source.landmarkOfPoint[v];
    if (landmark < 0)
    {
      continue;
    }
    const auto partner = std::find(
      target.landmarkOfPoint.data(), target.landmarkOfPoint.data() + target.pointCount(), landmark);
    ASSERT_NE(partner, target.landmarkOfPoint.data() + target.pointCount());
    const auto t = static_cast<int>(partner - target.landmarkOfPoint.data());
    EXPECT_LT((result.source.map.point.row(v) - target.position.row(t)).norm(), tolerance)
      << source.landmarkNames[landmark];
    ++checked;
  }
  EXPECT_GE(checked, static_cast<int>(pair.landmarks.landmarks.size()));
}

TEST(MapPair, TheMapAndItsInverseComposeToNearlyTheIdentity)
{
  const BearPair pair;
  const MapResult& result = bearMap();
  const PointMap& forward = result.source.map;
  const PointMap& backward = result.target.map;
  const int points = pair.source.vertexCount();
  std::vector<double> roundTrip;
  for (int v = 0; v < points; ++v)
  {
    const int t = forward.inputTriangle[v];
    Eigen::RowVector3d back = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      back += forward.inputBarycentric(v, k) * backward.point.row(pair.target.triangles(t, k));
    }
    roundTrip.push_back((back - pair.source.points.row(v)).norm() / diagonal(pair.source));
  }
  std::sort(roundTrip.begin(), roundTrip.end());
  double mean = 0.0;
  for (const double d : roundTrip)
  {
    mean += d / roundTrip.size();
  }
  // The bounds of the Python test of the same pair (0.005 and 0.05 on the
  // bear's diagonal of 2.25): the two piecewise-linear maps live on
  // different meshes, and the back's flattening stretches.
  EXPECT_LT(mean, 2.2e-3);
  EXPECT_LT(roundTrip[roundTrip.size() * 99 / 100], 2.2e-2);
}

TEST(MapPair, TheAlignmentLeavesNoFoldAndEveryStageIsTimed)
{
  const MapResult& result = bearMap();
  EXPECT_EQ(
    result.boundaryTransfer.source.flipped.sum() + result.boundaryTransfer.target.flipped.sum(), 0);
  EXPECT_EQ(result.cages.table.flipped.sum(), 0);
  EXPECT_EQ(result.cages.table.interiorLandmarks.sum(), 1);
  // An interior point beside the boundary can fall a hair outside the
  // partner part, whose boundary runs in chords across the reference's
  // corners: it goes to the closest triangle.
  EXPECT_LE(result.source.map.closestCount, 2);
  EXPECT_LT(result.source.map.maxOutsideDistance, 1e-4);
  // Every stage that ran; the refinement is off by default.
  for (int s = 0; s < mapStageCount; ++s)
  {
    const auto stage = static_cast<MapStage>(s);
    if (stage == MapStage::MapRefinement)
    {
      EXPECT_EQ(result.seconds[s], 0.0);
      EXPECT_TRUE(result.refinement.parts.empty());
      continue;
    }
    EXPECT_GT(result.seconds[s], 0.0) << mapStageName(stage);
  }
}

TEST(MapPair, ProgressRisesToOneAndACancelStopsTheJob)
{
  const BearPair pair;
  MapOptions options;
  std::vector<double> reported;
  options.progress = [&](double fraction)
  {
    reported.push_back(fraction);
    if (fraction > 0.5)
    {
      throw Cancelled();
    }
  };
  EXPECT_THROW(mapPair(pair.source, pair.target, pair.landmarks, options), Cancelled);
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  // The job stopped at the callback that threw: nothing reported after it.
  EXPECT_EQ(std::count_if(reported.begin(), reported.end(), [](double f) { return f > 0.5; }), 1);
  EXPECT_LT(reported.back(), mapStageStart(MapStage::BoundaryTransfer));
}

TEST(MapPair, AnErrorNamesItsStage)
{
  const BearPair pair;
  // The bear's landmarks on a sphere of fewer vertices: the target's cut fails.
  try
  {
    mapPair(pair.source, dt::cgalMesh("sphere"), pair.landmarks);
    FAIL() << "expected an error";
  }
  catch (const Error& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind("cut target: ", 0), 0u) << error.what();
  }
}

} // namespace

namespace
{
int cageFolds(const MapResult& result)
{
  return static_cast<int>(result.cages.table.flipped.sum());
}

TEST(MapPair, SlitsToTheFingersAndToesLeaveTheCageNoFold)
{
  // CGAL's man against Homer, the loop round wrists and ankles: hands and
  // feet inside one part, which his flattening shrinks. With the automatic
  // slits (the default) to the fingertips and toes, nothing folds, no part
  // goes onto a common disk, and the stretch falls tenfold.
  const auto source = dt::cgalMesh("man");
  const auto target = dt::cgalMesh("homer");
  const auto file = readLandmarks(dt::testingDataPath("man_homer_wrists_fingers.landmarks.json"));
  MapOptions without;
  without.automaticSlits = false;
  const MapResult unslit = mapPair(source, target, file, without);
  const MapResult slit = mapPair(source, target, file);
  EXPECT_EQ(slit.automaticSlits.size(), 4u);
  EXPECT_EQ(cageFolds(slit), 0);
  EXPECT_EQ(slit.boundaryTransfer.source.commonDisk.sum(), 0);
  // The man's part with the hands and feet stretches far less.
  const auto& l2 = slit.source.segmentation.mesh.partStretchL2;
  EXPECT_LT(l2.maxCoeff(), 0.1 * unslit.source.segmentation.mesh.partStretchL2.maxCoeff());
}
} // namespace

namespace
{
const SuiteCase& smallCase(const std::string& name)
{
  static const std::vector<SuiteCase> suite = generateSuite(SuiteSize::Small);
  return *std::find_if(
    suite.begin(), suite.end(), [&](const SuiteCase& c) { return c.name == name; });
}

/// Mean distance from each source vertex's image to its true image, and the
/// largest over the vertices below `below` (the lower legs), over sqrt(area).
std::pair<double, double> groundTruthErrors(
  const SuiteCase& c, const MapResult& result, double below)
{
  double sum = 0.0;
  double lowest = 0.0;
  const double scale = std::sqrt(surfaceArea(c.target));
  for (int v = 0; v < c.source.vertexCount(); ++v)
  {
    const double error =
      (result.source.map.point.row(v) - c.sourceToTarget.point.row(v)).norm() / scale;
    sum += error;
    if (c.source.points(v, 1) < below)
    {
      lowest = std::max(lowest, error);
    }
  }
  return {sum / c.source.vertexCount(), lowest};
}

TEST(MapPair, TheQuadrupedCutSagittallyMapsEachLegOntoItself)
{
  // The cow's halves each hold two legs, a horn and an ear: the automatic
  // slits open them, nothing folds, no part is left to the common disk (the
  // folds at the reflex corners of the slit parts are untangled), and every
  // point of a lower leg maps near its true image (the hooves lie 0.2 of
  // sqrt(area) apart at least), about as well as when the legs are on the
  // path instead.
  const SuiteCase& sagittal = smallCase("quadruped_sagittal");
  const MapResult result = mapPair(sagittal.source, sagittal.target, sagittal.landmarks);
  EXPECT_GE(result.automaticSlits.size(), 4u);
  EXPECT_EQ(cageFolds(result), 0);
  EXPECT_EQ(
    result.boundaryTransfer.source.flipped.sum() + result.boundaryTransfer.target.flipped.sum(), 0);
  EXPECT_EQ(result.boundaryTransfer.source.commonDisk.sum(), 0);
  const auto [mean, legs] = groundTruthErrors(sagittal, result, -0.2);
  EXPECT_LT(legs, 0.05);
  const SuiteCase& legsOnPath = smallCase("quadruped_legs");
  const auto [legsMean, ignored] = groundTruthErrors(
    legsOnPath, mapPair(legsOnPath.source, legsOnPath.target, legsOnPath.landmarks), -0.2);
  EXPECT_LT(mean, 1.5 * legsMean);
}
} // namespace

namespace
{
TEST(MapPair, TheMapIsContinuousAcrossTheSlits)
{
  // The cow's tail, horns and ears slit: the two copies of each point of a
  // slit, one on either side of it, map to the same point of the bull, on
  // its partner slit, so the map has no seam there.
  const auto source = dt::cgalMesh("cow");
  const auto target = dt::cgalMesh("bull");
  const MapResult result =
    mapPair(source, target, readLandmarks(dt::testingDataPath("cow_bull_horns.landmarks.json")));
  ASSERT_FALSE(result.automaticSlits.empty());
  // The slit parts' interiors fold at the reflex corners where the two
  // animals differ; untangled, neither part goes to the common disk.
  EXPECT_EQ(result.boundaryTransfer.source.commonDisk.sum(), 0);
  EXPECT_EQ(
    result.boundaryTransfer.source.flipped.sum() + result.boundaryTransfer.target.flipped.sum(), 0);
  const SegmentedMesh& cut = result.source.segmentation.mesh;
  std::vector<std::vector<int>> copies(cut.pointCount());
  for (int v = 0; v < cut.pointCount(); ++v)
  {
    copies[cut.uncutPoint[v]].push_back(v);
  }
  const double tolerance = 1e-6 * diagonal(target);
  int checked = 0;
  for (const auto& segment : result.source.segmentation.segments)
  {
    if (segment.openPath < 0)
    {
      continue;
    }
    for (const int uncut : segment.uncutPoints)
    {
      ASSERT_GE(copies[uncut].size(), 1u);
      for (const int copy : copies[uncut])
      {
        EXPECT_LT(
          (result.source.map.point.row(copy) - result.source.map.point.row(copies[uncut].front()))
            .norm(),
          tolerance);
      }
      checked += copies[uncut].size() > 1 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 50);
}
} // namespace
