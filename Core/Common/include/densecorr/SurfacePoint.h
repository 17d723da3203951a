// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_SurfacePoint_h
#define densecorr_SurfacePoint_h

#include "densecorr/Mesh.h"

#include <Eigen/Core>

namespace densecorr
{

/// A point on a triangle mesh. At a vertex when `vertex` >= 0 (then
/// `triangle` is one of its triangles and `barycentric` that corner's unit
/// weights); otherwise inside triangle `triangle` with weights `barycentric`
/// of its three corners in cell order (non-negative, summing to 1).
struct SurfacePoint
{
  int vertex = -1;
  int triangle = -1;
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);

  bool isVertex() const { return vertex >= 0; }
};

/// The point of triangle t of mesh at weights (in cell order, summing to 1);
/// a unit weight makes it the vertex point of that corner, so that a point
/// found at a corner compares equal to the vertex however it was found.
inline SurfacePoint surfacePointOn(const TriangleMesh& mesh, int t, const Eigen::Vector3d& weights)
{
  for (int k = 0; k < 3; ++k)
  {
    if (weights[k] == 1.0)
    {
      return {mesh.triangles(t, k), t, Eigen::Vector3d::Unit(k)};
    }
  }
  return {-1, t, weights};
}

/// The 3-D position of p on mesh.
inline Eigen::Vector3d position(const TriangleMesh& mesh, const SurfacePoint& p)
{
  if (p.isVertex())
  {
    return mesh.points.row(p.vertex).transpose();
  }
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    x += p.barycentric[k] * mesh.points.row(mesh.triangles(p.triangle, k)).transpose();
  }
  return x;
}

} // namespace densecorr

#endif
