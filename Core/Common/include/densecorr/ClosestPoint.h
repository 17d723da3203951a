// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_ClosestPoint_h
#define densecorr_ClosestPoint_h

#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace densecorr
{

/// The closest point to p on triangle (a, b, c), exact up to rounding (the
/// Voronoi-region method of Ericson, Real-Time Collision Detection, 5.1.5).
/// Degenerate triangles (collinear or repeated corners) are treated as their
/// three edges.
///
/// Inputs:
///   p  query point
///   a, b, c  triangle corners
/// Outputs:
///   barycentric  if not null, weights of a, b, c (non-negative, summing to
///     1; exactly 0 or 1 where the closest point is on an edge or a corner)
/// Returns the closest point.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c, Eigen::Vector3d* barycentric = nullptr);

/// The closest point of a whole mesh to a query, and how far it is.
struct ClosestPoint
{
  /// A face point (vertex -1) of the closest triangle, weights as
  /// closestPointOnTriangle() gives them (a unit weight at a corner).
  SurfacePoint point;
  double distance = 0.0;
};

/// Closest points of one mesh for any number of queries: built once (an
/// AABB tree over the triangles, O(#F log #F), about as long as 600
/// searches through all triangles), each query then costs O(log #F) instead
/// of #F triangle tests. For a few queries, closestSurfacePoints() is faster.
///
/// The answer is the exhaustive search's: the tree proposes a triangle, and
/// every triangle whose box lies as near as it is measured with
/// closestPointOnTriangle(), so that the tree's own rounding never decides.
/// Ties go to the lowest triangle, as in a search that takes triangles in
/// order and keeps the first of equally close ones.
///
/// The index holds its own copy of the corners: it stays valid when the
/// mesh it was built from goes.
class ClosestPointIndex
{
public:
  /// mesh: #V by 3 points, #F by 3 triangles; densecorr::Error when #F is 0.
  explicit ClosestPointIndex(const TriangleMesh& mesh);
  ~ClosestPointIndex();
  ClosestPointIndex(ClosestPointIndex&&) noexcept;
  ClosestPointIndex& operator=(ClosestPointIndex&&) noexcept;
  ClosestPointIndex(const ClosestPointIndex&) = delete;
  ClosestPointIndex& operator=(const ClosestPointIndex&) = delete;

  /// The closest point of the mesh to query. densecorr::Error when the query
  /// is not finite or so far away that its squared distance overflows.
  ClosestPoint closest(const Eigen::Vector3d& query) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The closest surface points of mesh to the queries, exact, ties to the
/// lowest triangle: for a few hundred queries or more through a
/// ClosestPointIndex, for fewer by one pass over the triangles, which is
/// then faster than building the index (the answers are the same).
///
/// Inputs:
///   mesh  #V by 3 points, #F by 3 triangles; densecorr::Error when #F is 0
///   queries  points in space
/// Outputs:
///   distances  if not null, resized to queries.size(): distance of each
///     query to its closest point
/// Returns one SurfacePoint per query; one at a corner (a unit weight) is a
/// vertex SurfacePoint (surfacePointOn()).
std::vector<SurfacePoint> closestSurfacePoints(const TriangleMesh& mesh,
  const std::vector<Eigen::Vector3d>& queries, std::vector<double>* distances = nullptr);

} // namespace densecorr

#endif
