// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/GeodesicDistance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>

namespace
{
using densecorr::DistanceMethod;
using densecorr::SurfaceGeodesics;
using densecorr::SurfacePoint;

/// Vertex v as a SurfacePoint: on one of its triangles, unit weight there.
SurfacePoint vertexPoint(const densecorr::TriangleMesh& mesh, int v)
{
  SurfacePoint p;
  p.vertex = v;
  for (int f = 0; f < mesh.triangleCount() && p.triangle < 0; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.triangles(f, k) == v)
      {
        p.triangle = f;
        p.barycentric = Eigen::Vector3d::Unit(k);
      }
    }
  }
  return p;
}

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

TEST(GeodesicDistance, FlatGridIsEuclidean)
{
  const auto mesh = densecorr::testing::grid(10, 10, 0.1);
  const SurfaceGeodesics geodesics(mesh);
  const Eigen::VectorXd d = geodesics.distancesFrom(vertexPoint(mesh, 0), DistanceMethod::Exact);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    EXPECT_NEAR(d[v], mesh.points.row(v).norm(), 1e-9) << "vertex " << v;
  }
  // A face seed: the exact distance is still the straight line.
  SurfacePoint seed;
  seed.triangle = 57;
  seed.barycentric = Eigen::Vector3d(0.2, 0.3, 0.5);
  const Eigen::Vector3d x = densecorr::position(mesh, seed);
  const Eigen::VectorXd fromFace = geodesics.distancesFrom(seed, DistanceMethod::Exact);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    EXPECT_NEAR(fromFace[v], (mesh.points.row(v).transpose() - x).norm(), 1e-9);
  }
  EXPECT_NEAR(geodesics.exactDistance(seed, vertexPoint(mesh, 120)),
    (mesh.points.row(120).transpose() - x).norm(), 1e-9);
}

/// On the unit sphere the polyhedral distance approaches the great-circle
/// distance; CGAL's sphere has 162 points, so the gap is the chordal one.
TEST(GeodesicDistance, SphereMatchesGreatCircles)
{
  const auto mesh = densecorr::testing::cgalMesh("sphere");
  const Eigen::Vector3d seed = mesh.points.row(0).normalized();
  const SurfaceGeodesics geodesics(mesh);
  for (const DistanceMethod method : {DistanceMethod::Exact, DistanceMethod::Heat})
  {
    const Eigen::VectorXd d = geodesics.distancesFrom(vertexPoint(mesh, 0), method);
    double worst = 0.0;
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      const double radius = mesh.points.row(v).norm();
      const double angle =
        std::acos(std::clamp(seed.dot(mesh.points.row(v).transpose() / radius), -1.0, 1.0));
      worst = std::max(worst, std::abs(d[v] - angle * radius) / (M_PI * radius));
    }
    std::cout << (method == DistanceMethod::Exact ? "exact" : "heat")
              << ": largest error over half the circumference " << worst << "\n";
    EXPECT_LT(worst, method == DistanceMethod::Exact ? 0.02 : 0.05);
  }
}

/// A loose piece beside the mesh is out of reach: infinitely far by either
/// method, the rest as without it.
TEST(GeodesicDistance, OtherComponentsAreInfinitelyFar)
{
  const auto sphere = densecorr::testing::cgalMesh("sphere");
  densecorr::TriangleMesh both;
  both.points.resize(2 * sphere.vertexCount(), 3);
  both.points << sphere.points, sphere.points.rowwise() + Eigen::RowVector3d(5.0, 0.0, 0.0);
  both.triangles.resize(2 * sphere.triangleCount(), 3);
  both.triangles << sphere.triangles, sphere.triangles.array() + sphere.vertexCount();
  const SurfaceGeodesics alone(sphere);
  const SurfaceGeodesics geodesics(both);
  for (const DistanceMethod method : {DistanceMethod::Exact, DistanceMethod::Heat})
  {
    const Eigen::VectorXd d = geodesics.distancesFrom(vertexPoint(both, 0), method);
    const Eigen::VectorXd reference = alone.distancesFrom(vertexPoint(sphere, 0), method);
    EXPECT_LT((d.head(sphere.vertexCount()) - reference).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_TRUE(d.tail(sphere.vertexCount()).array().isInf().all());
  }
}

/// The heat method against exact geodesics on a real mesh, and their times.
TEST(GeodesicDistance, HeatIsCloseToExactOnBull)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const SurfaceGeodesics geodesics(mesh);
  auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd exact =
    geodesics.distancesFrom(vertexPoint(mesh, 0), DistanceMethod::Exact);
  const double exactSeconds = seconds(start);
  start = std::chrono::steady_clock::now();
  const Eigen::VectorXd heat = geodesics.distancesFrom(vertexPoint(mesh, 0), DistanceMethod::Heat);
  const double heatSeconds = seconds(start);
  const double largest = exact.maxCoeff();
  const double mean = (heat - exact).cwiseAbs().mean() / largest;
  const double worst = (heat - exact).cwiseAbs().maxCoeff() / largest;
  std::cout << mesh.triangleCount() << " triangles: exact " << exactSeconds << " s, heat "
            << heatSeconds << " s; heat error over the largest distance: mean " << mean << ", max "
            << worst << "\n";
  EXPECT_LT(mean, 0.02);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(geodesics.resolve(DistanceMethod::Automatic), DistanceMethod::Exact);
}

/// exactDistance() searches a patch round its first point; it must agree
/// with the search over the whole mesh, near and far.
TEST(GeodesicDistance, PatchDistanceMatchesWholeMesh)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const SurfaceGeodesics geodesics(mesh);
  SurfacePoint a;
  a.triangle = 4000;
  a.barycentric = Eigen::Vector3d(0.3, 0.3, 0.4);
  const Eigen::VectorXd whole = geodesics.distancesFrom(a, DistanceMethod::Exact);
  for (const int v :
    {mesh.triangles(4001, 0), mesh.triangles(4100, 1), mesh.triangles(5000, 2), 17, 3000})
  {
    SurfacePoint b = vertexPoint(mesh, v);
    b.vertex = -1;
    EXPECT_NEAR(geodesics.exactDistance(a, b), whole[v], 1e-9 * whole.maxCoeff()) << "vertex " << v;
  }
}

TEST(GeodesicDistance, SeedOffTheMeshIsAnError)
{
  const auto mesh = densecorr::testing::grid(2, 2, 1.0);
  const SurfaceGeodesics geodesics(mesh);
  SurfacePoint outside;
  outside.vertex = 99;
  outside.triangle = 0;
  EXPECT_THROW(geodesics.distancesFrom(outside), densecorr::Error);
}
} // namespace
