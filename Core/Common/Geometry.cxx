// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Geometry.h"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <vector>

namespace densecorr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_2 toPoint(const Eigen::Vector2d& x)
{
  return {x.x(), x.y()};
}

Eigen::Vector2d corner(const Triangles& F, const Points2& uv, int f, int k)
{
  return uv.row(F(f, k)).transpose();
}
} // namespace

double triangleArea(const Points& V, const Triangles& F, int f)
{
  const Eigen::Vector3d a = V.row(F(f, 0));
  const Eigen::Vector3d b = V.row(F(f, 1));
  const Eigen::Vector3d c = V.row(F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

double surfaceArea(const Points& V, const Triangles& F)
{
  double area = 0.0;
  for (int f = 0; f < F.rows(); ++f)
  {
    area += triangleArea(V, F, f);
  }
  return area;
}

Eigen::Matrix<double, 3, 2> surfaceJacobian(
  const Points& V, const Points2& uv, const Triangles& F, int f)
{
  Eigen::Matrix2d planar;
  Eigen::Matrix<double, 3, 2> spatial;
  for (int k = 0; k < 2; ++k)
  {
    planar.col(k) = (uv.row(F(f, k + 1)) - uv.row(F(f, 0))).transpose();
    spatial.col(k) = (V.row(F(f, k + 1)) - V.row(F(f, 0))).transpose();
  }
  if (planar.determinant() == 0.0)
  {
    return Eigen::Matrix<double, 3, 2>::Zero();
  }
  return spatial * planar.inverse();
}

double signedArea(const Triangles& F, const Points2& uv, int f)
{
  const Eigen::Vector2d a = corner(F, uv, f, 0);
  return 0.5 * cross(corner(F, uv, f, 1) - a, corner(F, uv, f, 2) - a);
}

double totalSignedArea(const Triangles& F, const Points2& uv)
{
  double area = 0.0;
  for (int f = 0; f < F.rows(); ++f)
  {
    area += signedArea(F, uv, f);
  }
  return area;
}

bool isCounterClockwise(
  const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  return CGAL::orientation(toPoint(a), toPoint(b), toPoint(c)) == CGAL::LEFT_TURN;
}

bool isFlipped(const Triangles& F, const Points2& uv, int f)
{
  return !isCounterClockwise(corner(F, uv, f, 0), corner(F, uv, f, 1), corner(F, uv, f, 2));
}

int countFlipped(const Triangles& F, const Points2& uv)
{
  int flipped = 0;
  for (int f = 0; f < F.rows(); ++f)
  {
    flipped += isFlipped(F, uv, f) ? 1 : 0;
  }
  return flipped;
}

bool isSimplePolygon(const Points2& corners)
{
  std::vector<Kernel::Point_2> points;
  points.reserve(corners.rows());
  for (Eigen::Index i = 0; i < corners.rows(); ++i)
  {
    points.push_back(toPoint(corners.row(i).transpose()));
  }
  return CGAL::is_simple_2(points.begin(), points.end(), Kernel());
}

} // namespace densecorr
