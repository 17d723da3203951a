// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/ClosestPoint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace
{
Eigen::Vector3d corner(const densecorr::TriangleMesh& mesh, int t, int k)
{
  return mesh.points.row(mesh.triangles(t, k)).transpose();
}

/// The search ClosestPointIndex replaced: every triangle in order, the first
/// of equally close ones kept.
densecorr::ClosestPoint bruteForce(const densecorr::TriangleMesh& mesh, const Eigen::Vector3d& q)
{
  densecorr::ClosestPoint best;
  double best2 = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    Eigen::Vector3d w;
    const Eigen::Vector3d x = densecorr::closestPointOnTriangle(
      q, corner(mesh, t, 0), corner(mesh, t, 1), corner(mesh, t, 2), &w);
    if ((x - q).squaredNorm() < best2)
    {
      best2 = (x - q).squaredNorm();
      best.point = {-1, t, w};
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

/// Queries round the bull: near it, far from it, on its vertices (each a tie
/// between all the triangles round the vertex) and on its edges' midpoints.
std::vector<Eigen::Vector3d> queriesRound(const densecorr::TriangleMesh& mesh)
{
  const Eigen::Vector3d low = mesh.points.colwise().minCoeff().transpose();
  const Eigen::Vector3d high = mesh.points.colwise().maxCoeff().transpose();
  const double scale = (high - low).norm();
  std::mt19937 random(11);
  std::normal_distribution<double> gaussian;
  std::uniform_int_distribution<int> triangle(0, mesh.triangleCount() - 1);
  std::vector<Eigen::Vector3d> queries;
  for (const double spread : {0.01, 0.1, 0.5, 3.0})
  {
    for (int i = 0; i < 250; ++i)
    {
      const Eigen::Vector3d near = corner(mesh, triangle(random), 0);
      queries.push_back(near +
        spread * scale * Eigen::Vector3d(gaussian(random), gaussian(random), gaussian(random)));
    }
  }
  for (int i = 0; i < 100; ++i)
  {
    const int t = triangle(random);
    queries.push_back(corner(mesh, t, i % 3));
    queries.push_back((corner(mesh, t, 0) + corner(mesh, t, 1)) / 2.0);
  }
  return queries;
}
} // namespace

TEST(ClosestPointOnTriangle, EachVoronoiRegionGivesExactWeights)
{
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  Eigen::Vector3d w;
  // Above the interior: the orthogonal projection.
  EXPECT_TRUE(densecorr::closestPointOnTriangle({0.5, 0.5, 3}, a, b, c, &w)
                .isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(w.isApprox(Eigen::Vector3d(0.5, 0.25, 0.25)));
  // Beyond each corner: the corner itself, with an exact unit weight.
  EXPECT_EQ(densecorr::closestPointOnTriangle({-1, -1, 1}, a, b, c, &w), a);
  EXPECT_EQ(w, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(densecorr::closestPointOnTriangle({5, -1, 0}, a, b, c, &w), b);
  EXPECT_EQ(w, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(densecorr::closestPointOnTriangle({-1, 5, 0}, a, b, c, &w), c);
  EXPECT_EQ(w, Eigen::Vector3d(0, 0, 1));
  // Beyond each edge: a point of the edge, the opposite weight exactly 0.
  EXPECT_TRUE(
    densecorr::closestPointOnTriangle({1, -3, 1}, a, b, c, &w).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_EQ(w[2], 0.0);
  EXPECT_TRUE(
    densecorr::closestPointOnTriangle({2, 2, 0}, a, b, c, &w).isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_EQ(w[0], 0.0);
  EXPECT_TRUE(
    densecorr::closestPointOnTriangle({-1, 1, 0}, a, b, c, &w).isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_EQ(w[1], 0.0);
}

TEST(ClosestPointOnTriangle, MatchesDenseSamplingOnRandomTriangles)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  const auto randomPoint = [&]
  { return Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random)); };
  constexpr int steps = 200;
  for (int trial = 0; trial < 200; ++trial)
  {
    const Eigen::Vector3d a = randomPoint(), b = randomPoint(), c = randomPoint();
    const Eigen::Vector3d p = 2.0 * randomPoint();
    Eigen::Vector3d w;
    const Eigen::Vector3d x = densecorr::closestPointOnTriangle(p, a, b, c, &w);
    EXPECT_GE(w.minCoeff(), 0.0);
    EXPECT_NEAR(w.sum(), 1.0, 1e-12);
    EXPECT_LT((w[0] * a + w[1] * b + w[2] * c - x).norm(), 1e-12);
    double sampled = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= steps; ++i)
    {
      for (int j = 0; i + j <= steps; ++j)
      {
        const Eigen::Vector3d y = a + (b - a) * i / steps + (c - a) * j / steps;
        sampled = std::min(sampled, (y - p).norm());
      }
    }
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / steps;
    EXPECT_LE((x - p).norm(), sampled + 1e-12) << "trial " << trial;
    EXPECT_GE((x - p).norm(), sampled - spacing) << "trial " << trial;
  }
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesAreTheirEdges)
{
  Eigen::Vector3d w;
  // Collinear corners: the closest point of the segment from a to c.
  const Eigen::Vector3d x =
    densecorr::closestPointOnTriangle({1.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, &w);
  EXPECT_TRUE(x.isApprox(Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_TRUE((w[0] * Eigen::Vector3d(0, 0, 0) + w[1] * Eigen::Vector3d(1, 0, 0) +
    w[2] * Eigen::Vector3d(2, 0, 0))
                .isApprox(x));
  // All corners equal.
  EXPECT_EQ(densecorr::closestPointOnTriangle({3, 4, 5}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}),
    Eigen::Vector3d(1, 1, 1));
}

TEST(ClosestPointIndex, MatchesTheSearchThroughEveryTriangleOnARealMesh)
{
  const auto bull = densecorr::testing::cgalMesh("bull");
  const double scale = (bull.points.colwise().maxCoeff() - bull.points.colwise().minCoeff()).norm();
  const densecorr::ClosestPointIndex index(bull);
  for (const Eigen::Vector3d& q : queriesRound(bull))
  {
    const densecorr::ClosestPoint expected = bruteForce(bull, q);
    const densecorr::ClosestPoint found = index.closest(q);
    // The same triangle, ties included: the index measures its candidates
    // as the search does and breaks ties the same way.
    EXPECT_EQ(found.point.triangle, expected.point.triangle) << q.transpose();
    EXPECT_FALSE(found.point.isVertex());
    EXPECT_LE((found.point.barycentric - expected.point.barycentric).cwiseAbs().maxCoeff(), 1e-12)
      << q.transpose();
    EXPECT_NEAR(found.distance, expected.distance, 1e-12 * scale) << q.transpose();
    EXPECT_NEAR((densecorr::position(bull, found.point) - q).norm(), found.distance, 1e-12 * scale);
  }
}

TEST(ClosestPointIndex, OutlivesTheMeshItWasBuiltFrom)
{
  auto mesh = std::make_unique<densecorr::TriangleMesh>(densecorr::testing::cgalMesh("bull"));
  const densecorr::TriangleMesh copy = *mesh;
  densecorr::ClosestPointIndex index(*mesh);
  mesh.reset();
  const densecorr::ClosestPointIndex moved = std::move(index);
  const Eigen::Vector3d q = corner(copy, 100, 1) + Eigen::Vector3d(0.01, 0.02, 0.03);
  EXPECT_EQ(moved.closest(q).point.triangle, bruteForce(copy, q).point.triangle);
}

TEST(ClosestPointIndex, RefusesAnEmptyMeshAndQueriesWithoutADistance)
{
  EXPECT_THROW(densecorr::ClosestPointIndex(densecorr::TriangleMesh()), densecorr::Error);
  const densecorr::ClosestPointIndex index(densecorr::testing::cgalMesh("bull"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(index.closest({nan, 0, 0}), densecorr::Error);
  EXPECT_THROW(index.closest({1e300, 1e300, 0}), densecorr::Error);
}

TEST(ClosestSurfacePoints, ACornerIsAVertexPointAndDistancesAreReported)
{
  const auto bull = densecorr::testing::cgalMesh("bull");
  const std::vector<Eigen::Vector3d> queries{corner(bull, 7, 2), corner(bull, 7, 2) * 1.5};
  std::vector<double> distances;
  const auto points = densecorr::closestSurfacePoints(bull, queries, &distances);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].vertex, bull.triangles(7, 2));
  EXPECT_EQ(distances[0], 0.0);
  EXPECT_NEAR(distances[1], bruteForce(bull, queries[1]).distance, 1e-12);
}

TEST(ClosestSurfacePoints, ManyQueriesThroughTheIndexGiveWhatOneAtATimeGives)
{
  // Enough queries for the index, each also asked alone (one pass over the
  // triangles): the same answers to the last bit.
  const auto bull = densecorr::testing::cgalMesh("bull");
  const std::vector<Eigen::Vector3d> queries = queriesRound(bull);
  ASSERT_GE(queries.size(), 600u);
  std::vector<double> distances;
  const auto points = densecorr::closestSurfacePoints(bull, queries, &distances);
  ASSERT_EQ(points.size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); i += 7)
  {
    std::vector<double> alone;
    const auto one = densecorr::closestSurfacePoints(bull, {queries[i]}, &alone);
    EXPECT_EQ(points[i].vertex, one[0].vertex) << i;
    EXPECT_EQ(points[i].triangle, one[0].triangle) << i;
    EXPECT_EQ(points[i].barycentric, one[0].barycentric) << i;
    EXPECT_EQ(distances[i], alone[0]) << i;
  }
}
