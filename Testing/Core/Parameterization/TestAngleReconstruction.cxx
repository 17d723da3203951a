// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Distortion.h"
#include "densecorr/Geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace
{
using densecorr::pi;

/// An irregular planar disk: a jittered n by n grid in the plane z = 0.
densecorr::TriangleMesh jitteredGrid(int n)
{
  auto mesh = densecorr::testing::grid(n, n, 1.0 / n);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double dx = 0.3 * std::sin(12.9898 * i + 78.233 * j);
      const double dy = 0.3 * std::cos(39.3468 * i + 11.135 * j);
      mesh.points.row(j * (n + 1) + i) << (i + dx) / n, (j + dy) / n, 0.0;
    }
  }
  return mesh;
}

densecorr::Points2 pinnedRows(const densecorr::Points2& uv, const densecorr::Indices& pinned)
{
  densecorr::Points2 rows(pinned.size(), 2);
  for (Eigen::Index i = 0; i < pinned.size(); ++i)
  {
    rows.row(i) = uv.row(pinned[i]);
  }
  return rows;
}
} // namespace

TEST(AngleReconstruction, CornerAnglesSumToPiEvenWhenDegenerate)
{
  densecorr::Points V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0;
  densecorr::Triangles F(2, 3);
  F << 0, 1, 2, 0, 1, 3; // the second triangle has vertices 0 and 3 at one point
  const Eigen::VectorXd angles = densecorr::cornerAngles(V, F);
  EXPECT_NEAR(angles[0], pi / 2, 1e-15);
  EXPECT_NEAR(angles[1], pi / 4, 1e-15);
  EXPECT_NEAR(angles[2], pi / 4, 1e-15);
  EXPECT_NEAR(angles.segment<3>(3).sum(), pi, 1e-15);
  EXPECT_NEAR(angles[4], 0.0, 1e-15);
}

TEST(AngleReconstruction, ReproducesAPlanarMeshFromTwoPins)
{
  const auto mesh = jitteredGrid(12);
  const densecorr::Points2 truth = mesh.points.leftCols<2>();
  const Eigen::VectorXd angles = densecorr::cornerAngles(mesh.points, mesh.triangles);
  densecorr::Indices pinned(2);
  pinned << 0, mesh.vertexCount() - 1;
  const auto uv =
    densecorr::reconstructFromAngles(mesh.triangles, angles, pinned, pinnedRows(truth, pinned));
  EXPECT_LT((uv - truth).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(AngleReconstruction, ReproducesASimilarityImageFromAllBoundaryPins)
{
  const auto mesh = jitteredGrid(10);
  const Eigen::Matrix2d similarity = 2.5 * Eigen::Rotation2Dd(1.2).toRotationMatrix();
  const densecorr::Points2 truth =
    (mesh.points.leftCols<2>() * similarity.transpose()).rowwise() + Eigen::RowVector2d(4.0, -1.0);
  const densecorr::Indices boundary =
    densecorr::diskBoundaryLoop(mesh.triangles, mesh.vertexCount());
  const auto uv = densecorr::reconstructFromAngles(mesh.triangles,
    densecorr::cornerAngles(mesh.points, mesh.triangles), boundary, pinnedRows(truth, boundary));
  EXPECT_LT((uv - truth).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(AngleReconstruction, PinnedVerticesStayWhereTheyArePut)
{
  // Angles of a curved surface cannot be matched exactly: the pins still hold.
  auto mesh = jitteredGrid(8);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    mesh.points(v, 2) = 0.3 * std::sin(3.0 * mesh.points(v, 0)) * std::cos(2.0 * mesh.points(v, 1));
  }
  densecorr::Indices pinned(3);
  pinned << 0, 8, 80;
  densecorr::Points2 where(3, 2);
  where << 0, 0, 1, 0, 0.5, 1;
  const auto uv = densecorr::reconstructFromAngles(
    mesh.triangles, densecorr::cornerAngles(mesh.points, mesh.triangles), pinned, where);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(uv.row(pinned[i]), where.row(i));
  }
  EXPECT_TRUE(uv.allFinite());
}

TEST(AngleReconstruction, LSCMOfAPlanarMeshIsAnIsometry)
{
  const auto mesh = jitteredGrid(16);
  const auto uv = densecorr::flattenLSCM(mesh.points, mesh.triangles);
  const auto d = densecorr::measureDistortion(mesh.points, mesh.triangles, uv);
  EXPECT_NEAR(d.stretchL2, 1.0, 1e-9);
  EXPECT_NEAR(d.stretchLinf, 1.0, 1e-9);
  EXPECT_NEAR(d.uvScale, 1.0, 1e-9); // the result already has the 3-D area
  EXPECT_EQ(d.flippedCount, 0);
}

TEST(AngleReconstruction, NeedleAnglesStayFinite)
{
  const auto mesh = jitteredGrid(4);
  Eigen::VectorXd angles = densecorr::cornerAngles(mesh.points, mesh.triangles);
  angles.segment<3>(0) << 0.0, 0.0, pi;         // a collapsed triangle
  angles.segment<3>(3) << 1e-9, pi / 2, pi / 2; // a needle
  densecorr::Indices pinned(2);
  pinned << 0, 24;
  densecorr::Points2 where(2, 2);
  where << 0, 0, 1, 1;
  EXPECT_TRUE(densecorr::reconstructFromAngles(mesh.triangles, angles, pinned, where).allFinite());
}

TEST(AngleReconstruction, RejectsBadPins)
{
  const auto mesh = jitteredGrid(3);
  const Eigen::VectorXd angles = densecorr::cornerAngles(mesh.points, mesh.triangles);
  const auto reconstruct = [&](std::initializer_list<int> pins, const densecorr::Points2& where)
  {
    densecorr::Indices pinned(static_cast<Eigen::Index>(pins.size()));
    std::copy(pins.begin(), pins.end(), pinned.data());
    return densecorr::reconstructFromAngles(mesh.triangles, angles, pinned, where);
  };
  const densecorr::Points2 two = (densecorr::Points2(2, 2) << 0, 0, 1, 0).finished();
  EXPECT_THROW(reconstruct({0}, two.topRows<1>()), densecorr::Error);
  EXPECT_THROW(reconstruct({0, 0}, two), densecorr::Error);
  EXPECT_THROW(reconstruct({0, 16}, two), densecorr::Error);
  EXPECT_THROW(reconstruct({0, 1, 2}, two), densecorr::Error);
  EXPECT_THROW(reconstruct({0, 1}, densecorr::Points2::Zero(2, 2)), densecorr::Error);
  EXPECT_THROW(densecorr::reconstructFromAngles(
                 mesh.triangles, angles.head(5), densecorr::Indices::LinSpaced(2, 0, 1), two),
    densecorr::Error);
  EXPECT_NO_THROW(reconstruct({0, 15}, two));
}
