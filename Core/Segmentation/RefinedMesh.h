// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the path cutter: a mesh refined from an input mesh by inserting
// points, where every point and triangle remembers where it lies on the input.
#ifndef densecorr_RefinedMesh_h
#define densecorr_RefinedMesh_h

#include "densecorr/GeodesicPath.h"
#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace densecorr
{

inline std::uint64_t edgeKey(int a, int b)
{
  const auto lo = static_cast<std::uint64_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint64_t>(a < b ? b : a);
  return (hi << 32) | lo;
}

class RefinedMesh
{
public:
  explicit RefinedMesh(const TriangleMesh& input);

  int vertexCount() const { return static_cast<int>(points_.size()); }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  const Eigen::Vector3d& point(int v) const { return points_[v]; }
  const Eigen::Vector3i& triangle(int f) const { return triangles_[f]; }
  int parentTriangle(int f) const { return parent_[f]; }
  int inputTriangle(int v) const { return inputTriangle_[v]; }
  const Eigen::Vector3d& inputBarycentric(int v) const { return inputBarycentric_[v]; }
  TriangleMesh mesh() const;

  /// The vertex at input location p, inserted by splitting the refined
  /// triangle or edge that contains it, or an existing vertex when p is within
  /// `snap` (barycentric) of it.
  int insert(const SurfacePoint& p, double snap);

  /// Inserts each path's edge points and makes each path a chain of refined
  /// edges: the triangles crossed are re-triangulated so that every
  /// sub-triangle lies on one side. Returns, per path, its vertex ids.
  /// Paths must not touch or cross (checked before).
  std::vector<std::vector<int>> insertPaths(
    const std::vector<std::vector<PathPoint>>& paths, const HalfedgeTopology& topology);

  /// The weights of vertex v in input triangle `inputTri`, which must contain it.
  Eigen::Vector3d barycentricIn(int v, int inputTri) const;

private:
  int addVertex(const Eigen::Vector3d& x, int inputTri, const Eigen::Vector3d& barycentric);
  void setTriangle(int f, const Eigen::Vector3i& corners, int parent);
  int splitTriangle(int f, const Eigen::Vector3d& weights);
  int splitEdge(int a, int b, double t);
  std::vector<int> trianglesWithEdge(int a, int b) const;
  Eigen::Vector3d locate(int f, const Eigen::Vector3d& inputWeights) const;
  int edgePointVertex(const PathPoint& p, const HalfedgeTopology& topology,
    std::unordered_map<std::uint64_t, std::vector<std::pair<double, int>>>& splits);
  void retriangulate(
    int f, const std::vector<int>& polygon, const std::vector<std::pair<int, int>>& chords);

  const TriangleMesh& input_;
  std::vector<Eigen::Vector3d> points_;
  std::vector<Eigen::Vector3i> triangles_;
  std::vector<int> parent_;
  std::vector<int> inputTriangle_;
  std::vector<Eigen::Vector3d> inputBarycentric_;
  /// Refined triangles of each input triangle that has been split.
  std::unordered_map<int, std::vector<int>> children_;
  /// Triangles around each vertex, kept for the vertices that insert() touches.
  std::vector<std::vector<int>> trianglesAtVertex_;
};

} // namespace densecorr

#endif
