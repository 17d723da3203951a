// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ClosestPoint.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>

namespace densecorr
{

namespace
{
// The tree only proposes and filters triangles; closestPointOnTriangle()
// measures them. No exact predicates needed.
using Kernel = CGAL::Simple_cartesian<double>;
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

/// Boxes within the closest distance plus this fraction of the scene's size
/// are searched: it covers the rounding by which the tree's distances and
/// closestPointOnTriangle()'s differ, so no tie or near-tie is missed.
constexpr double searchMargin = 1e-9;

/// Fewer queries than this are answered by one pass over the triangles:
/// building a ClosestPointIndex costs about as much as 600 such passes (on
/// 500k triangles 0.8 s, against 1.3 ms a pass), and a landmark file mostly
/// holds a few dozen points.
constexpr std::size_t indexedFrom = 600;

Error tooFar()
{
  return Error("closest point: a query is too far from the mesh (or not a number) for its "
               "distance to be computed");
}

Kernel::Point_3 toCgal(const Eigen::Vector3d& p)
{
  return {p.x(), p.y(), p.z()};
}

Eigen::Vector3d toEigen(const Kernel::Point_3& p)
{
  return {p.x(), p.y(), p.z()};
}

Eigen::Vector3d closestPointOnSegment(
  const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double* t)
{
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  *t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return *t == 1.0 ? b : Eigen::Vector3d(a + *t * ab);
}

Eigen::Vector3d closestPointOnEdges(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, Eigen::Vector3d* barycentric)
{
  const Eigen::Vector3d* corners[3] = {&a, &b, &c};
  Eigen::Vector3d best;
  double bestDistance2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    double t = 0.0;
    const Eigen::Vector3d x = closestPointOnSegment(p, *corners[k], *corners[(k + 1) % 3], &t);
    const double distance2 = (x - p).squaredNorm();
    if (distance2 < bestDistance2)
    {
      bestDistance2 = distance2;
      best = x;
      if (barycentric)
      {
        barycentric->setZero();
        (*barycentric)[k] = 1.0 - t;
        (*barycentric)[(k + 1) % 3] = t;
      }
    }
  }
  return best;
}

} // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, Eigen::Vector3d* barycentric)
{
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  if (ab.cross(ac).squaredNorm() == 0.0)
  {
    return closestPointOnEdges(p, a, b, c, barycentric);
  }
  const auto result = [barycentric](const Eigen::Vector3d& x, const Eigen::Vector3d& weights)
  {
    if (barycentric)
    {
      *barycentric = weights;
    }
    return x;
  };
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return result(a, Eigen::Vector3d::Unit(0));
  }
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return result(b, Eigen::Vector3d::Unit(1));
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return result(a + v * ab, {1.0 - v, v, 0.0});
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return result(c, Eigen::Vector3d::Unit(2));
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return result(a + w * ac, {1.0 - w, 0.0, w});
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return result(b + w * (c - b), {0.0, 1.0 - w, w});
  }
  // Inside. Rounding can leave a tiny negative area next to an edge; clamping
  // keeps the weights a convex combination.
  Eigen::Vector3d weights = Eigen::Vector3d(va, vb, vc).cwiseMax(0.0);
  weights /= weights.sum();
  return result(weights[0] * a + weights[1] * b + weights[2] * c, weights);
}

namespace
{
/// The closest points of mesh to a few queries, exact, in one pass over the
/// triangles (each loaded once for all queries), skipping those whose box is
/// farther than the best so far; ties to the lowest triangle.
std::vector<ClosestPoint> closestInOnePass(
  const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& queries)
{
  const std::size_t n = queries.size();
  std::vector<double> best2(n, std::numeric_limits<double>::infinity());
  std::vector<ClosestPoint> best(n);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    const Eigen::Vector3d a = mesh.points.row(mesh.triangles(t, 0)).transpose();
    const Eigen::Vector3d b = mesh.points.row(mesh.triangles(t, 1)).transpose();
    const Eigen::Vector3d c = mesh.points.row(mesh.triangles(t, 2)).transpose();
    const Eigen::Vector3d low = a.cwiseMin(b).cwiseMin(c);
    const Eigen::Vector3d high = a.cwiseMax(b).cwiseMax(c);
    for (std::size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector3d& q = queries[i];
      const double box2 = (low - q).cwiseMax(q - high).cwiseMax(0.0).squaredNorm();
      if (box2 >= best2[i])
      {
        continue;
      }
      Eigen::Vector3d weights;
      const double distance2 = (closestPointOnTriangle(q, a, b, c, &weights) - q).squaredNorm();
      if (distance2 < best2[i])
      {
        best2[i] = distance2;
        best[i].point = {-1, t, weights};
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    // Only a query whose squared distance to every triangle overflows, or a
    // NaN, finds no triangle.
    if (best[i].point.triangle < 0)
    {
      throw tooFar();
    }
    best[i].distance = std::sqrt(best2[i]);
  }
  return best;
}
} // namespace

struct ClosestPointIndex::Impl
{
  explicit Impl(const TriangleMesh& mesh);

  /// Squared distance from query to triangle t, and the weights there.
  double distance2(int t, const Eigen::Vector3d& query, Eigen::Vector3d& weights) const;
  /// The triangles whose boxes come within reach of query, in index order.
  std::vector<int> near(const Eigen::Vector3d& query, double reach) const;

  std::vector<Triangle3> triangles;
  Tree tree;
  /// The largest coordinate magnitude of the mesh: the scale of rounding.
  double extent = 0.0;
};

ClosestPointIndex::Impl::Impl(const TriangleMesh& mesh)
{
  if (mesh.triangleCount() == 0)
  {
    throw Error("ClosestPointIndex: the mesh has no triangles");
  }
  triangles.reserve(mesh.triangleCount());
  const auto corner = [&](int t, int k) { return toCgal(mesh.points.row(mesh.triangles(t, k))); };
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    triangles.emplace_back(corner(t, 0), corner(t, 1), corner(t, 2));
  }
  tree.insert(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  extent = mesh.points.cwiseAbs().maxCoeff();
}

double ClosestPointIndex::Impl::distance2(
  int t, const Eigen::Vector3d& query, Eigen::Vector3d& weights) const
{
  const Triangle3& triangle = triangles[t];
  const Eigen::Vector3d x = closestPointOnTriangle(query, toEigen(triangle.vertex(0)),
    toEigen(triangle.vertex(1)), toEigen(triangle.vertex(2)), &weights);
  return (x - query).squaredNorm();
}

std::vector<int> ClosestPointIndex::Impl::near(const Eigen::Vector3d& query, double reach) const
{
  std::vector<TriangleIterator> hits;
  tree.all_intersected_primitives(
    Kernel::Iso_cuboid_3(toCgal(query.array() - reach), toCgal(query.array() + reach)),
    std::back_inserter(hits));
  std::vector<int> indices;
  indices.reserve(hits.size());
  for (const TriangleIterator hit : hits)
  {
    indices.push_back(static_cast<int>(hit - triangles.cbegin()));
  }
  std::sort(indices.begin(), indices.end());
  return indices;
}

ClosestPointIndex::ClosestPointIndex(const TriangleMesh& mesh)
  : impl_(std::make_unique<Impl>(mesh))
{
}

ClosestPointIndex::~ClosestPointIndex() = default;
ClosestPointIndex::ClosestPointIndex(ClosestPointIndex&&) noexcept = default;
ClosestPointIndex& ClosestPointIndex::operator=(ClosestPointIndex&&) noexcept = default;

ClosestPoint ClosestPointIndex::closest(const Eigen::Vector3d& query) const
{
  if (!query.allFinite())
  {
    throw tooFar();
  }
  const auto proposed = impl_->tree.closest_point_and_primitive(toCgal(query)).second;
  ClosestPoint best;
  best.point.triangle = static_cast<int>(proposed - impl_->triangles.cbegin());
  double best2 = impl_->distance2(best.point.triangle, query, best.point.barycentric);
  if (!std::isfinite(best2))
  {
    throw tooFar();
  }
  const double distance = std::sqrt(best2);
  const double scale = distance + impl_->extent + query.cwiseAbs().maxCoeff();
  for (const int t : impl_->near(query, distance + searchMargin * scale))
  {
    Eigen::Vector3d weights;
    const double d2 = impl_->distance2(t, query, weights);
    if (d2 < best2 || (d2 == best2 && t < best.point.triangle))
    {
      best2 = d2;
      best.point = {-1, t, weights};
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

std::vector<SurfacePoint> closestSurfacePoints(const TriangleMesh& mesh,
  const std::vector<Eigen::Vector3d>& queries, std::vector<double>* distances)
{
  if (mesh.triangleCount() == 0)
  {
    throw Error("closestSurfacePoints: the mesh has no triangles");
  }
  std::vector<ClosestPoint> found;
  if (queries.size() < indexedFrom)
  {
    found = closestInOnePass(mesh, queries);
  }
  else
  {
    const ClosestPointIndex index(mesh);
    found.reserve(queries.size());
    std::transform(queries.begin(), queries.end(), std::back_inserter(found),
      [&](const Eigen::Vector3d& q) { return index.closest(q); });
  }
  std::vector<SurfacePoint> result;
  result.reserve(found.size());
  for (const ClosestPoint& f : found)
  {
    result.push_back(surfacePointOn(mesh, f.point.triangle, f.point.barycentric));
  }
  if (distances)
  {
    distances->resize(found.size());
    std::transform(found.begin(), found.end(), distances->begin(),
      [](const ClosestPoint& f) { return f.distance; });
  }
  return result;
}

} // namespace densecorr
