// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"

#include "densecorr/Geometry.h"
#include "densecorr/MapRefinement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace densecorr;

/// A height field over a 16 by 16 grid of the unit square, flattened by
/// projection onto its (x, y) plane: its map onto itself through those
/// planar positions is the identity, the one map of energy 4.
struct HeightField
{
  explicit HeightField(double height)
    : mesh(densecorr::testing::grid(16, 16, 1.0 / 16))
    , uv(mesh.points.leftCols(2))
    , landmark(Indices::Constant(mesh.vertexCount(), -1))
  {
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      mesh.points(v, 2) = height * std::sin(2.0 * mesh.points(v, 0)) * std::cos(mesh.points(v, 1));
    }
    landmark[8 * 17 + 8] = 0;
  }
  FlatPart part(const Points2& planar) const
  {
    return {mesh.points, planar, mesh.triangles, landmark};
  }

  TriangleMesh mesh;
  Points2 uv;
  Indices landmark;
};

/// The planar positions moved by a smooth swirl that vanishes on the
/// boundary (and at the landmark at the centre, whose swirl is 0 there too).
Points2 swirled(const Points2& uv, double amount)
{
  Points2 moved = uv;
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    const double x = uv(v, 0), y = uv(v, 1);
    const double bump = std::sin(pi * x) * std::sin(pi * y);
    const double angle = amount * bump * bump;
    const Eigen::Vector2d offset(x - 0.5, y - 0.5);
    moved.row(v) << 0.5 + std::cos(angle) * offset.x() - std::sin(angle) * offset.y(),
      0.5 + std::sin(angle) * offset.x() + std::cos(angle) * offset.y();
  }
  return moved;
}

TEST(MapRefinement, TheIdentityHasEnergyFourAndNoDistortion)
{
  const HeightField field(0.3);
  const MapDistortion figures =
    measureMapDistortion(field.part(field.uv), field.part(field.uv)).summary();
  EXPECT_NEAR(figures.energy, 4.0, 1e-9);
  EXPECT_NEAR(figures.areaMean, 0.0, 1e-9);
  EXPECT_NEAR(figures.areaP90, 0.0, 1e-9);
  // s1 / s2 comes through the square root of the eigenvalues' gap, which
  // turns a round-off of 1e-17 into one of 1e-9.
  EXPECT_NEAR(figures.conformalMean, 1.0, 1e-7);
  const auto result = refineMap(field.part(field.uv), field.part(field.uv));
  EXPECT_TRUE(result.skipped.empty()) << result.skipped;
  EXPECT_LT((result.uv - field.uv).cwiseAbs().maxCoeff(), 1e-9);
}

/// From a swirled start, Newton finds the identity again, on a flat and on
/// a curved target (where the lift's Jacobians are not the identity's).
TEST(MapRefinement, ASwirledMapRelaxesBackToTheIdentity)
{
  for (const double height : {0.0, 0.3})
  {
    const HeightField field(height);
    const Points2 start = swirled(field.uv, 0.8);
    ASSERT_EQ(countFlipped(field.mesh.triangles, start), 0);
    MapRefinementOptions options;
    options.maximumIterations = 50;
    options.relativeDecrease = 1e-4;
    const auto result = refineMap(field.part(start), field.part(field.uv), options);
    ASSERT_TRUE(result.skipped.empty()) << result.skipped;
    const MapDistortion before = result.before.summary(), after = result.after.summary();
    EXPECT_GT(before.energy, 4.05) << height;
    EXPECT_LT(after.energy, 4.0 + 1e-8) << height;
    EXPECT_LT((result.uv - field.uv).cwiseAbs().maxCoeff(), 1e-4) << height;
    EXPECT_EQ(countFlipped(field.mesh.triangles, result.uv), 0);
    EXPECT_LT(result.iterations, 20) << "Newton converges fast near the optimum";
  }
}

TEST(MapRefinement, BoundaryAndLandmarksStayExactlyWhereTheyWere)
{
  const HeightField field(0.3);
  const Points2 start = swirled(field.uv, 0.8);
  const auto result = refineMap(field.part(start), field.part(field.uv));
  int fixedCount = 0;
  for (Eigen::Index v = 0; v < start.rows(); ++v)
  {
    const double x = field.uv(v, 0), y = field.uv(v, 1);
    const bool onBoundary = x == 0.0 || y == 0.0 || x == 1.0 || y == 1.0;
    if (onBoundary || field.landmark[v] >= 0)
    {
      EXPECT_EQ(result.uv.row(v), start.row(v)) << v;
      ++fixedCount;
    }
  }
  EXPECT_EQ(fixedCount, 64 + 1);
  EXPECT_GT((result.uv - start).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(MapRefinement, TheSizeOfTheTargetDoesNotCount)
{
  const HeightField field(0.3);
  HeightField larger(0.3);
  larger.mesh.points *= 7.0;
  const Points2 start = swirled(field.uv, 0.5);
  const auto same = refineMap(field.part(start), field.part(field.uv));
  const auto scaled = refineMap(field.part(start), larger.part(field.uv));
  EXPECT_NEAR(scaled.before.summary().energy, same.before.summary().energy, 1e-9);
  EXPECT_LT((scaled.uv - same.uv).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(MapRefinement, AFoldedPartIsLeftAsItIsAndSaysWhy)
{
  const HeightField field(0.0);
  Points2 folded = field.uv;
  folded.row(3 * 17 + 3) = field.uv.row(5 * 17 + 5);
  ASSERT_GT(countFlipped(field.mesh.triangles, folded), 0);
  const auto result = refineMap(field.part(folded), field.part(field.uv));
  EXPECT_TRUE(result.skippedForFolds);
  EXPECT_NE(result.skipped.find("folded"), std::string::npos) << result.skipped;
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.uv, folded);
}

} // namespace
