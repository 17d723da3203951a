// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/Distortion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

namespace
{
/// A jittered grid in the plane z = 0: n by n squares, two triangles each.
densecorr::TriangleMesh planarGrid(int n)
{
  auto mesh = densecorr::testing::grid(n, n, 1.0 / n);
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double jitter =
        (i > 0 && i < n && j > 0 && j < n) ? 0.2 * std::sin(7.0 * i + 3.0 * j) : 0.0;
      mesh.points.row(j * (n + 1) + i) << (i + jitter) / n, (j - jitter) / n, 0.0;
    }
  }
  return mesh;
}

densecorr::Points2 affineImage(const densecorr::Points& V, const Eigen::Matrix2d& A)
{
  return (V.leftCols<2>() * A.transpose()).rowwise() + Eigen::RowVector2d(0.3, -0.7);
}
} // namespace

TEST(Distortion, IsometryIsExactlyOne)
{
  const auto mesh = planarGrid(8);
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  // A similarity: the area normalisation removes its scale.
  const auto d = densecorr::measureDistortion(
    mesh.points, mesh.triangles, affineImage(mesh.points, 3.0 * rotation));
  EXPECT_NEAR(d.stretchL2, 1.0, 1e-12);
  EXPECT_NEAR(d.stretchLinf, 1.0, 1e-12);
  EXPECT_NEAR(d.angleErrorMax, 0.0, 1e-12);
  EXPECT_NEAR(d.uvScale, 1.0 / 3.0, 1e-12);
  EXPECT_EQ(d.flippedCount, 0);
  EXPECT_EQ(d.degenerateCount, 0);
}

TEST(Distortion, AffineMapHasItsSingularValues)
{
  // Singular values 3 and 1.5 (determinant 4.5): after scaling by
  // 1 / sqrt(4.5) they are sqrt(2) and 1 / sqrt(2), and the Jacobian from the
  // plane back to 3-D has their inverses, 1 / sqrt(2) and sqrt(2).
  const auto mesh = planarGrid(6);
  const Eigen::Matrix2d A = Eigen::Rotation2Dd(0.4).toRotationMatrix() *
    Eigen::Vector2d(3.0, 1.5).asDiagonal() * Eigen::Rotation2Dd(-1.1).toRotationMatrix();
  const auto d =
    densecorr::measureDistortion(mesh.points, mesh.triangles, affineImage(mesh.points, A));
  const double l2 = std::sqrt((2.0 + 0.5) / 2.0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    EXPECT_NEAR(d.faceStretchLinf[f], std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(d.faceStretchL2[f], l2, 1e-12);
  }
  EXPECT_NEAR(d.stretchL2, l2, 1e-12);
  EXPECT_NEAR(d.stretchLinf, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(d.uvScale, 1.0 / std::sqrt(4.5), 1e-12);
  EXPECT_GT(d.angleErrorMax, 0.1);
}

TEST(Distortion, PartStretchIsAreaWeighted)
{
  // Two triangles of 3-D areas 1/2 and 2, stretched differently.
  densecorr::Points V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, -3, 1, 0;
  densecorr::Triangles F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  // The first triangle is stretched along x by 2 and squeezed along y by 1/2;
  // the second is kept; vertex 3 moves to stay affine on the second one.
  densecorr::Points2 uv(4, 2);
  uv << 0, 0, 2, 0, 2, 0.5, -3, 1;
  // Planar areas: 1/2 and 0.5 * det([2, 0.5], [-3, 1]) = 1.75.
  const auto d = densecorr::measureDistortion(V, F, uv);
  const double s = d.uvScale;
  EXPECT_NEAR(s, std::sqrt(2.5 / 2.25), 1e-12);
  // Face 0: the plane-to-3-D Jacobian is diag(1 / 2, 2) / s.
  EXPECT_NEAR(d.faceStretchLinf[0], 2.0 / s, 1e-12);
  EXPECT_NEAR(d.faceStretchL2[0], std::sqrt((0.25 + 4.0) / 2.0) / s, 1e-12);
  const double expected = std::sqrt((0.5 * d.faceStretchL2[0] * d.faceStretchL2[0] +
                                      2.0 * d.faceStretchL2[1] * d.faceStretchL2[1]) /
    2.5);
  EXPECT_NEAR(d.stretchL2, expected, 1e-12);
  EXPECT_DOUBLE_EQ(d.stretchLinf, std::max(d.faceStretchLinf[0], d.faceStretchLinf[1]));
}

TEST(Distortion, CountsFlippedAndDegenerateTriangles)
{
  auto mesh = planarGrid(4);
  densecorr::Points2 uv = mesh.points.leftCols<2>();
  // Mirror one interior vertex across its neighbourhood: its fan folds over.
  const int centre = 2 * 5 + 2;
  uv.row(centre) << 0.5 + 0.6, 0.5;
  // Collapse a boundary corner onto its neighbour: the one triangle with both
  // is degenerate.
  uv.row(0) = uv.row(1);
  const auto d = densecorr::measureDistortion(mesh.points, mesh.triangles, uv);
  EXPECT_GT(d.flippedCount, 0);
  EXPECT_EQ(d.degenerateCount, 1);
  EXPECT_TRUE(std::isinf(d.stretchLinf));
  EXPECT_TRUE(std::isinf(d.stretchL2));
}

TEST(Distortion, RejectsMismatchedSizes)
{
  const auto mesh = planarGrid(2);
  EXPECT_THROW(
    densecorr::measureDistortion(mesh.points, mesh.triangles, densecorr::Points2::Zero(3, 2)),
    densecorr::Error);
}
