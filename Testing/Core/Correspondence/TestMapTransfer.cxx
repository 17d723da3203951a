// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"

#include "densecorr/MapTransfer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace densecorr;

/// The exact map of every point of `to` onto `from`, two grids of the same
/// unit square: the triangle holding it and its weights there.
MeshMap exactMap(const TriangleMesh& to, int cells)
{
  MeshMap map{Indices(to.vertexCount()), Points(to.vertexCount(), 3), to.points};
  const double h = 1.0 / cells;
  for (int v = 0; v < to.vertexCount(); ++v)
  {
    const double x = to.points(v, 0) / h, y = to.points(v, 1) / h;
    const int i = std::min(cells - 1, static_cast<int>(x)),
              j = std::min(cells - 1, static_cast<int>(y));
    const double s = x - i, t = y - j;
    // Square (i, j): triangle a, a+1, a+n+2 below the diagonal, a, a+n+2, a+n+1 above.
    const bool below = s >= t;
    map.triangle[v] = 2 * (j * cells + i) + (below ? 0 : 1);
    map.barycentric.row(v) << (below ? Eigen::RowVector3d(1.0 - s, s - t, t)
                                     : Eigen::RowVector3d(1.0 - t, s, t - s));
  }
  return map;
}

TEST(MapTransfer, ALinearFieldIsCarriedExactlyAndLabelsAreNeverBlended)
{
  const TriangleMesh from = densecorr::testing::grid(8, 8, 1.0 / 8);
  const TriangleMesh to = densecorr::testing::grid(13, 13, 1.0 / 13);
  const MeshMap map = exactMap(to, 8);
  Eigen::MatrixXd field(from.vertexCount(), 2), labels(from.vertexCount(), 1);
  for (int v = 0; v < from.vertexCount(); ++v)
  {
    field.row(v) << 2.0 * from.points(v, 0) + 3.0 * from.points(v, 1), -from.points(v, 1);
    labels(v, 0) = from.points(v, 0) < 0.5 ? 7.0 : 9.0;
  }
  const Eigen::MatrixXd carried =
    transferPointValues(from.triangles, field, map, TransferRule::Interpolate);
  const Eigen::MatrixXd carriedLabels =
    transferPointValues(from.triangles, labels, map, TransferRule::NearestCorner);
  for (int v = 0; v < to.vertexCount(); ++v)
  {
    const double x = to.points(v, 0), y = to.points(v, 1);
    EXPECT_NEAR(carried(v, 0), 2.0 * x + 3.0 * y, 1e-12);
    EXPECT_NEAR(carried(v, 1), -y, 1e-12);
    EXPECT_TRUE(carriedLabels(v, 0) == 7.0 || carriedLabels(v, 0) == 9.0);
    if (std::abs(x - 0.5) > 1.0 / 8)
    {
      EXPECT_EQ(carriedLabels(v, 0), x < 0.5 ? 7.0 : 9.0) << v;
    }
  }
}

TEST(MapTransfer, ATriangleTakesTheValueOfTheTriangleUnderItsCentre)
{
  const TriangleMesh from = densecorr::testing::grid(4, 4, 0.25);
  const TriangleMesh to = densecorr::testing::grid(12, 12, 1.0 / 12);
  Eigen::MatrixXd ids(from.triangleCount(), 1);
  for (int f = 0; f < from.triangleCount(); ++f)
  {
    ids(f, 0) = f;
  }
  const Eigen::MatrixXd carried = transferCellValues(from, ids, to.triangles, exactMap(to, 4));
  for (int f = 0; f < to.triangleCount(); ++f)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centre += to.points.row(to.triangles(f, k)).transpose() / 3.0;
    }
    // The 12 by 12 grid nests in the 4 by 4 one: each centre lies inside one
    // coarse triangle, away from its edges.
    const int i = static_cast<int>(centre.x() / 0.25), j = static_cast<int>(centre.y() / 0.25);
    const double s = centre.x() / 0.25 - i, t = centre.y() / 0.25 - j;
    EXPECT_EQ(carried(f, 0), 2 * (j * 4 + i) + (s >= t ? 0 : 1)) << f;
  }
}

TEST(MapTransfer, MorphBlendsEachPointTowardsItsImage)
{
  const TriangleMesh mesh = densecorr::testing::grid(3, 3, 1.0);
  MeshMap map{Indices::Zero(mesh.vertexCount()), Points::Zero(mesh.vertexCount(), 3), mesh.points};
  map.point.col(2).setConstant(4.0);
  map.triangle[5] = -1;
  const Points half = morphPoints(mesh.points, map, 0.5);
  EXPECT_EQ(morphPoints(mesh.points, map, 0.0), mesh.points);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    EXPECT_DOUBLE_EQ(half(v, 2), v == 5 ? 0.0 : 2.0) << "a point without an image stays";
    EXPECT_DOUBLE_EQ(half(v, 0), mesh.points(v, 0));
  }
}

TEST(MapTransfer, AMapOfAnotherMeshIsRefusedNamingWhy)
{
  const TriangleMesh from = densecorr::testing::grid(2, 2, 1.0);
  const TriangleMesh to = densecorr::testing::grid(3, 3, 1.0);
  MeshMap map = exactMap(to, 2);
  map.triangle[4] = 8;
  const Eigen::MatrixXd values = Eigen::MatrixXd::Zero(from.vertexCount(), 1);
  try
  {
    transferPointValues(from.triangles, values, map, TransferRule::Interpolate);
    FAIL() << "no error";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("point 4"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("triangle 8"), std::string::npos) << error.what();
  }
  EXPECT_THROW(transferPointValues(from.triangles, Eigen::MatrixXd::Zero(3, 1), exactMap(to, 2),
                 TransferRule::Interpolate),
    Error);
  EXPECT_THROW(morphPoints(from.points, exactMap(to, 2), 1.0), Error);
}

} // namespace
