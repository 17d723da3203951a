// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_PlanarLocator_h
#define densecorr_PlanarLocator_h

#include "densecorr/Mesh.h"

#include <vector>

namespace densecorr
{

/// Where a point of the plane lies in a planar triangulation.
struct PlanarLocation
{
  /// The triangle (row of the triangle list).
  int triangle = -1;
  /// Weights of its corners in row order: non-negative, summing to 1.
  Eigen::Vector3d barycentric = Eigen::Vector3d(1.0, 0.0, 0.0);
  /// Whether the point lies in the triangle; when not, `triangle` is the
  /// closest one and `barycentric` its closest point.
  bool inside = false;
  /// Distance from the point to `triangle` (0 when inside).
  double distance = 0.0;
};

/// Point location in a planar triangulation through a uniform grid.
///
/// The grid covers the triangulation's bounding box with square cells, about
/// one per triangle; each triangle is listed (in CSR arrays) in every cell its
/// bounding box overlaps. A grid rather than a tree because the triangulations
/// searched are flattened parts: their triangles have comparable sizes (ABF++
/// keeps angles and the flattening keeps the 3-D area), so a triangle overlaps
/// O(1) cells and a cell lists O(1) triangles. Building is O(#F) and a query
/// O(1) expected, O(n) for n queries. Very uneven triangle sizes make big
/// triangles span many cells: slower, never wrong.
///
/// A query tests the triangles of its cell and keeps the one it lies most
/// inside (largest smallest weight), so that points on shared edges get one
/// answer. Weights down to -insideTolerance count as inside (round-off) and
/// are clamped. A point in no triangle gets the closest triangle, searched
/// ring of cells by ring outward until no farther cell can hold a closer one.
class PlanarLocator
{
public:
  /// Smallest barycentric weight still taken as inside.
  static constexpr double insideTolerance = 1e-12;

  /// uv: #V by 2 positions; F: #F by 3 triangles into uv (#F > 0), either
  /// orientation, so that folded triangles are found too. Zero-area triangles
  /// are only ever found as closest triangles.
  PlanarLocator(const Points2& uv, const Triangles& F);

  /// The triangle holding p, or else the closest one.
  PlanarLocation locate(const Eigen::Vector2d& p) const;

  /// Length of the diagonal of the triangulation's bounding box.
  double diagonal() const { return (upper_ - lower_).norm(); }

private:
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  int cellIndex(int i, int j) const { return j * columns_ + i; }
  /// Calls fn(triangle) for each triangle listed in cell (i, j) of the grid.
  template <typename Fn>
  void forEachInCell(int i, int j, Fn&& fn) const;
  PlanarLocation closest(const Eigen::Vector2d& p) const;

  Points2 uv_;
  Triangles triangles_;
  Eigen::Vector2d lower_;
  Eigen::Vector2d upper_;
  double cellSize_ = 1.0;
  int columns_ = 1;
  int rows_ = 1;
  /// Triangles of cell c: cellTriangles_[cellStart_[c] .. cellStart_[c + 1]).
  std::vector<int> cellStart_;
  std::vector<int> cellTriangles_;
};

} // namespace densecorr

#endif
