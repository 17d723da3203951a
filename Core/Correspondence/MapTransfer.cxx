// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MapTransfer.h"

#include "densecorr/ClosestPoint.h"

#include <limits>
#include <string>

namespace densecorr
{
namespace
{
constexpr double notANumber = std::numeric_limits<double>::quiet_NaN();

void requireTriangle(int triangle, Eigen::Index triangles, Eigen::Index point)
{
  if (triangle >= triangles)
  {
    throw Error("the map gives point " + std::to_string(point) + " an image on triangle " +
      std::to_string(triangle) + ", but the mesh it maps onto has " + std::to_string(triangles) +
      " triangles: the map is not of this mesh");
  }
}
} // namespace

Eigen::MatrixXd transferPointValues(const Triangles& fromTriangles, const Eigen::MatrixXd& values,
  const MeshMap& map, TransferRule rule)
{
  if (fromTriangles.size() > 0 && fromTriangles.maxCoeff() >= values.rows())
  {
    throw Error("the mesh the values come from has " + std::to_string(values.rows()) +
      " values, one per point, but its triangles use point " +
      std::to_string(fromTriangles.maxCoeff()));
  }
  const Eigen::Index points = map.triangle.size();
  Eigen::MatrixXd carried = Eigen::MatrixXd::Constant(points, values.cols(), notANumber);
  for (Eigen::Index v = 0; v < points; ++v)
  {
    const int f = map.triangle[v];
    if (f < 0)
    {
      continue;
    }
    requireTriangle(f, fromTriangles.rows(), v);
    if (rule == TransferRule::NearestCorner)
    {
      Eigen::Index corner = 0;
      map.barycentric.row(v).maxCoeff(&corner);
      carried.row(v) = values.row(fromTriangles(f, corner));
      continue;
    }
    carried.row(v).setZero();
    for (int k = 0; k < 3; ++k)
    {
      carried.row(v) += map.barycentric(v, k) * values.row(fromTriangles(f, k));
    }
  }
  return carried;
}

Eigen::MatrixXd transferCellValues(const TriangleMesh& from, const Eigen::MatrixXd& values,
  const Triangles& toTriangles, const MeshMap& map)
{
  const ClosestPointIndex closest(from);
  Eigen::MatrixXd carried =
    Eigen::MatrixXd::Constant(toTriangles.rows(), values.cols(), notANumber);
  for (Eigen::Index f = 0; f < toTriangles.rows(); ++f)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    bool mapped = true;
    for (int k = 0; k < 3; ++k)
    {
      const int v = toTriangles(f, k);
      mapped = mapped && map.triangle[v] >= 0;
      centroid += map.point.row(v).transpose() / 3.0;
    }
    if (mapped)
    {
      carried.row(f) = values.row(closest.closest(centroid).point.triangle);
    }
  }
  return carried;
}

Points morphPoints(const Points& points, const MeshMap& map, double blend)
{
  if (map.triangle.size() != points.rows())
  {
    throw Error("the map has " + std::to_string(map.triangle.size()) + " points, the mesh " +
      std::to_string(points.rows()) + ": the map is not of this mesh");
  }
  Points moved = points;
  for (Eigen::Index v = 0; v < points.rows(); ++v)
  {
    if (map.triangle[v] >= 0)
    {
      moved.row(v) = (1.0 - blend) * points.row(v) + blend * map.point.row(v);
    }
  }
  return moved;
}

} // namespace densecorr
