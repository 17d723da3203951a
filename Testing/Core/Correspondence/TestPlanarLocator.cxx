// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/ClosestPoint.h"
#include "densecorr/PlanarLocator.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace
{
using namespace densecorr;

/// A unit-square grid with its interior points moved at random by up to
/// `jitter` grid steps in each direction (small enough to fold nothing).
struct PlanarMesh
{
  Points2 uv;
  Triangles triangles;
};

PlanarMesh jitteredGrid(int n, double jitter, unsigned seed)
{
  const TriangleMesh grid = densecorr::testing::grid(n, n, 1.0 / n);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-jitter / n, jitter / n);
  PlanarMesh mesh{grid.points.leftCols<2>(), grid.triangles};
  for (int j = 1; j < n; ++j)
  {
    for (int i = 1; i < n; ++i)
    {
      mesh.uv.row(j * (n + 1) + i) += Eigen::RowVector2d(shift(random), shift(random));
    }
  }
  return mesh;
}

Eigen::Vector2d pointOf(const PlanarMesh& mesh, const PlanarLocation& location)
{
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    x += location.barycentric[k] * mesh.uv.row(mesh.triangles(location.triangle, k)).transpose();
  }
  return x;
}

/// The exact distance from p to the triangulation, by testing every triangle.
double bruteForceDistance(const PlanarMesh& mesh, const Eigen::Vector2d& p)
{
  const Eigen::Vector3d q(p.x(), p.y(), 0.0);
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangles.rows(); ++t)
  {
    Eigen::Vector3d corners[3];
    for (int k = 0; k < 3; ++k)
    {
      corners[k] << mesh.uv.row(mesh.triangles(t, k)).transpose(), 0.0;
    }
    best =
      std::min(best, (closestPointOnTriangle(q, corners[0], corners[1], corners[2]) - q).norm());
  }
  return best;
}

void expectConvexWeights(const PlanarLocation& location)
{
  EXPECT_GE(location.barycentric.minCoeff(), 0.0);
  EXPECT_NEAR(location.barycentric.sum(), 1.0, 1e-15);
}
} // namespace

TEST(PlanarLocator, FindsTheContainingTriangleOfRandomPoints)
{
  const PlanarMesh mesh = jitteredGrid(40, 0.3, 1);
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  std::mt19937 random(2);
  std::uniform_real_distribution<double> coordinate(0.0, 1.0);
  for (int i = 0; i < 20000; ++i)
  {
    const Eigen::Vector2d p(coordinate(random), coordinate(random));
    const PlanarLocation location = locator.locate(p);
    ASSERT_TRUE(location.inside) << p.transpose();
    EXPECT_EQ(location.distance, 0.0);
    expectConvexWeights(location);
    ASSERT_LT((pointOf(mesh, location) - p).norm(), 1e-14);
  }
}

TEST(PlanarLocator, PointsOnVerticesAndEdgesAreInside)
{
  const PlanarMesh mesh = jitteredGrid(10, 0.3, 3);
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  for (int t = 0; t < mesh.triangles.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector2d a = mesh.uv.row(mesh.triangles(t, k));
      const Eigen::Vector2d b = mesh.uv.row(mesh.triangles(t, (k + 1) % 3));
      for (const Eigen::Vector2d& p :
        {a, Eigen::Vector2d(0.5 * (a + b)), Eigen::Vector2d(0.7 * a + 0.3 * b)})
      {
        const PlanarLocation location = locator.locate(p);
        ASSERT_TRUE(location.inside) << p.transpose();
        expectConvexWeights(location);
        ASSERT_LT((pointOf(mesh, location) - p).norm(), 1e-15);
      }
    }
  }
}

TEST(PlanarLocator, PointsOutsideGetTheExactClosestTriangle)
{
  const PlanarMesh mesh = jitteredGrid(25, 0.3, 4);
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-0.5, 1.5);
  int outside = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const Eigen::Vector2d p(coordinate(random), coordinate(random));
    if (p.minCoeff() >= 0.0 && p.maxCoeff() <= 1.0)
    {
      continue;
    }
    ++outside;
    const PlanarLocation location = locator.locate(p);
    ASSERT_FALSE(location.inside);
    expectConvexWeights(location);
    // Far points too: the ring search must not stop at a nearer but wrong cell.
    ASSERT_NEAR(location.distance, bruteForceDistance(mesh, p), 1e-15) << p.transpose();
    ASSERT_NEAR((pointOf(mesh, location) - p).norm(), location.distance, 1e-14);
  }
  EXPECT_GT(outside, 1000);
}

TEST(PlanarLocator, RoundOffOutsideAnEdgeCountsAsInsideOnlyWithinTheTolerance)
{
  const PlanarMesh mesh = jitteredGrid(4, 0.0, 6);
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  const PlanarLocation justOutside = locator.locate(Eigen::Vector2d(0.5, -1e-14));
  EXPECT_TRUE(justOutside.inside);
  EXPECT_GE(justOutside.barycentric.minCoeff(), 0.0);
  const PlanarLocation outside = locator.locate(Eigen::Vector2d(0.5, -1e-9));
  EXPECT_FALSE(outside.inside);
  EXPECT_NEAR(outside.distance, 1e-9, 1e-15);
}

TEST(PlanarLocator, FindsFoldedTrianglesAndSkipsDegenerateOnes)
{
  // Clockwise triangles (a fold) are located like any other.
  PlanarMesh mesh = jitteredGrid(6, 0.2, 7);
  for (int t = 0; t < mesh.triangles.rows(); ++t)
  {
    std::swap(mesh.triangles(t, 1), mesh.triangles(t, 2));
  }
  const PlanarLocator folded(mesh.uv, mesh.triangles);
  const PlanarLocation location = folded.locate(Eigen::Vector2d(0.31, 0.62));
  EXPECT_TRUE(location.inside);
  EXPECT_LT((pointOf(mesh, location) - Eigen::Vector2d(0.31, 0.62)).norm(), 1e-15);

  // A zero-area triangle contains nothing, but is still the closest one.
  Points2 uv(3, 2);
  uv << 0.0, 0.0, 1.0, 0.0, 2.0, 0.0;
  const Triangles sliver = (Triangles(1, 3) << 0, 1, 2).finished();
  const PlanarLocator degenerate(uv, sliver);
  const PlanarLocation onSliver = degenerate.locate(Eigen::Vector2d(1.5, 0.0));
  EXPECT_FALSE(onSliver.inside);
  EXPECT_EQ(onSliver.distance, 0.0);
  const PlanarLocation above = degenerate.locate(Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(above.triangle, 0);
  EXPECT_NEAR(above.distance, 0.25, 1e-15);
}

TEST(PlanarLocator, ThinStripIsLocatedExactly)
{
  // A 1000:1 strip: cells follow the long side instead of shrinking to slivers.
  TriangleMesh strip = densecorr::testing::grid(2000, 2, 1.0);
  strip.points.col(1) *= 1e-3;
  const PlanarMesh mesh{strip.points.leftCols<2>(), strip.triangles};
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  for (double x : {0.0, 0.5, 999.25, 1999.9, 2000.0})
  {
    const PlanarLocation location = locator.locate(Eigen::Vector2d(x, 1.3e-3));
    ASSERT_TRUE(location.inside) << x;
    EXPECT_LT((pointOf(mesh, location) - Eigen::Vector2d(x, 1.3e-3)).norm(), 1e-12);
  }
  EXPECT_NEAR(locator.locate(Eigen::Vector2d(1000.0, 1.0)).distance, 1.0 - 2e-3, 1e-12);
}

TEST(PlanarLocator, RejectsEmptyAndNonFiniteInput)
{
  const PlanarMesh mesh = jitteredGrid(2, 0.0, 8);
  EXPECT_THROW(PlanarLocator(mesh.uv, Triangles(0, 3)), Error);
  Points2 bad = mesh.uv;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PlanarLocator(bad, mesh.triangles), Error);
  const PlanarLocator locator(mesh.uv, mesh.triangles);
  EXPECT_THROW(
    locator.locate(Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0.0)), Error);
}
