// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "DenseCorrTestMaps.h"
#include "SyntheticMeshes.h"
#include "densecorr/ClosestPoint.h"
#include "densecorr/GeodesicDistance.h"
#include "densecorr/Isopoints.h"
#include "densecorr/SuiteGenerator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
using densecorr::MeshMap;
using densecorr::TriangleMesh;

using densecorr::testing::identityMap;

TEST(Isopoints, LevelsAreEvenlySpacedInsideTheRange)
{
  Eigen::VectorXd distance(3);
  distance << 0.0, 11.0, std::numeric_limits<double>::infinity();
  const Eigen::VectorXd levels = densecorr::isocurveLevels(distance, 10);
  ASSERT_EQ(levels.size(), 10);
  for (int k = 0; k < 10; ++k)
  {
    EXPECT_DOUBLE_EQ(levels[k], k + 1.0);
  }
  EXPECT_THROW(densecorr::isocurveLevels(distance, 0), densecorr::Error);
  EXPECT_THROW(densecorr::isocurveLevels(Eigen::VectorXd::Zero(3), 10), densecorr::Error);
}

/// distance = x on a grid: each level is a straight line crossing every
/// horizontal and diagonal edge of one column once.
TEST(Isopoints, LinearFieldGivesStraightIsocurves)
{
  const TriangleMesh mesh = densecorr::testing::grid(10, 10, 0.1);
  const Eigen::VectorXd distance = mesh.points.col(0);
  const Eigen::VectorXd levels = densecorr::isocurveLevels(distance, 10);
  const auto isopoints = densecorr::extractIsopoints(mesh, distance, levels);
  ASSERT_EQ(isopoints.size(), 10u * 21u);
  for (std::size_t i = 0; i < isopoints.size(); ++i)
  {
    const auto& p = isopoints[i];
    EXPECT_EQ(p.isocurve, static_cast<int>(i / 21));
    EXPECT_FALSE(p.isVertex());
    EXPECT_NEAR(p.position.x(), levels[p.isocurve], 1e-12);
  }
}

TEST(Isopoints, LevelThroughVerticesGivesVertexIsopoints)
{
  const TriangleMesh mesh = densecorr::testing::grid(10, 10, 0.1);
  const Eigen::VectorXd distance = Eigen::VectorXd::LinSpaced(11, 0, 10).replicate(11, 1);
  const auto isopoints =
    densecorr::extractIsopoints(mesh, distance, Eigen::VectorXd::Constant(1, 5.0));
  ASSERT_EQ(isopoints.size(), 11u);
  for (const auto& p : isopoints)
  {
    EXPECT_TRUE(p.isVertex());
    EXPECT_EQ(p.edgeTail % 11, 5);
  }
}

TEST(Isopoints, IdentityMapHasZeroError)
{
  const TriangleMesh mesh = densecorr::testing::cgalMesh("bull");
  const MeshMap map = identityMap(mesh);
  densecorr::SurfacePoint seed;
  seed.vertex = 100;
  seed.triangle = map.triangle[100];
  const Eigen::VectorXd distance = densecorr::SurfaceGeodesics(mesh).distancesFrom(seed);
  const auto result = densecorr::evaluateIsopoints(mesh, mesh, map, map, distance);
  EXPECT_GT(result.sourceIsopoints.size(), 500u);
  EXPECT_LT(result.errors.maxCoeff(), 1e-12);
  EXPECT_EQ(result.levels.size(), 10);
}

/// The largest distance between a grid mesh and the smooth surface at the
/// same parameters (each triangle sampled on a fine barycentric grid).
double chordalError(const densecorr::ParameterGrid& grid, const TriangleMesh& mesh,
  const densecorr::ParametricSurface& surface)
{
  constexpr int steps = 12;
  double worst = 0.0;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const int i = f / 2 / grid.m;
    const int j = f / 2 % grid.m;
    // Corner parameters, unwrapped: (i+1)/n may be 1 although the vertex is at 0.
    const Eigen::Vector2d a(double(i) / grid.n, double(j) / grid.m);
    const Eigen::Vector2d c(double(i + 1) / grid.n, double(j + 1) / grid.m);
    const Eigen::Vector2d b =
      f % 2 == 0 ? Eigen::Vector2d(c.x(), a.y()) : Eigen::Vector2d(a.x(), c.y());
    for (int s = 0; s <= steps; ++s)
    {
      for (int t = 0; s + t <= steps; ++t)
      {
        const Eigen::Vector3d w(
          double(steps - s - t) / steps, double(s) / steps, double(t) / steps);
        const Eigen::Vector2d uv =
          w[0] * a + w[1] * (f % 2 == 0 ? b : c) + w[2] * (f % 2 == 0 ? c : b);
        densecorr::SurfacePoint p;
        p.triangle = f;
        p.barycentric = w;
        worst = std::max(worst, (densecorr::position(mesh, p) - surface(uv.x(), uv.y())).norm());
      }
    }
  }
  return worst;
}

/// Two tessellations of one torus under the exact parameter map. With
/// eps_S, eps_T the chordal errors of the two meshes (largest distance to the
/// smooth surface at equal parameters), an edge isopoint x = PL_S(u) is
/// carried to p with |p - x| <= eps_T (its edge's images are within eps_T of
/// the surface points that x's edge interpolates), projected to q on T with
/// |q - p| <= |p - PL_T(u)| <= 2 eps_T + eps_S, and q's deformed position is
/// within eps_S of q (the deformed corners are within eps_S of T's).
/// Hence error <= 2 eps_S + 3 eps_T.
TEST(Isopoints, ParameterMapErrorIsWithinTheChordalBound)
{
  const auto torus = [](double u, double v)
  {
    const double a = 2.0 * M_PI * u;
    const double b = 2.0 * M_PI * v;
    return Eigen::Vector3d((1.0 + 0.4 * std::cos(b)) * std::cos(a),
      (1.0 + 0.4 * std::cos(b)) * std::sin(a), 0.4 * std::sin(b));
  };
  const densecorr::ParameterGrid sourceGrid{32, 16, true};
  const densecorr::ParameterGrid targetGrid{45, 19, true};
  const TriangleMesh source = sourceGrid.tessellate(torus);
  const TriangleMesh target = targetGrid.tessellate(torus);
  const MeshMap sourceToTarget = densecorr::parameterMap(sourceGrid, targetGrid, target);
  const MeshMap targetToSource = densecorr::parameterMap(targetGrid, sourceGrid, source);
  densecorr::SurfacePoint seed;
  seed.vertex = 0;
  seed.triangle = 0;
  const Eigen::VectorXd distance = densecorr::SurfaceGeodesics(source).distancesFrom(seed);
  const auto result =
    densecorr::evaluateIsopoints(source, target, sourceToTarget, targetToSource, distance);
  const double bound =
    2.0 * chordalError(sourceGrid, source, torus) + 3.0 * chordalError(targetGrid, target, torus);
  std::cout << result.sourceIsopoints.size() << " isopoints: error mean " << result.errors.mean()
            << ", max " << result.errors.maxCoeff() << "; bound " << bound << "\n";
  EXPECT_LE(result.errors.maxCoeff(), bound);
  EXPECT_GT(result.errors.maxCoeff(), 0.0);
}

TEST(Isopoints, ProjectionFindsTheClosestPointLikeTheExhaustiveSearch)
{
  // Points scattered round CGAL's bull, projected by the tree and by
  // Landmarks.h's exhaustive search: the same distances.
  const TriangleMesh bull = densecorr::testing::cgalMesh("bull");
  densecorr::Points queries(200, 3);
  std::vector<Eigen::Vector3d> list;
  for (int q = 0; q < queries.rows(); ++q)
  {
    const Eigen::Vector3d p = bull.points.row(31 * q % bull.vertexCount()).transpose() +
      0.05 * Eigen::Vector3d(std::sin(q), std::cos(3.0 * q), std::sin(7.0 * q));
    queries.row(q) = p.transpose();
    list.push_back(p);
  }
  std::vector<double> exhaustive;
  densecorr::closestSurfacePoints(bull, list, &exhaustive);
  const auto projected = densecorr::projectOntoSurface(bull, queries);
  ASSERT_EQ(projected.size(), list.size());
  for (std::size_t q = 0; q < list.size(); ++q)
  {
    EXPECT_FALSE(projected[q].isVertex());
    EXPECT_NEAR((densecorr::position(bull, projected[q]) - list[q]).norm(), exhaustive[q], 1e-12);
  }
  EXPECT_THROW(densecorr::projectOntoSurface(TriangleMesh(), queries), densecorr::Error);
}

TEST(Isopoints, MissingImageIsNamed)
{
  const TriangleMesh mesh = densecorr::testing::grid(4, 4, 1.0);
  MeshMap map = identityMap(mesh);
  map.triangle[2] = -1;
  const Eigen::VectorXd distance = mesh.points.col(0);
  try
  {
    densecorr::evaluateIsopoints(mesh, mesh, map, map, distance);
    FAIL() << "expected an error";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("source vertex 2 has no image"), std::string::npos)
      << error.what();
  }
}
} // namespace
