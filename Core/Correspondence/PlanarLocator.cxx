// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PlanarLocator.h"

#include "densecorr/ClosestPoint.h"
#include "densecorr/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace densecorr
{

namespace
{
/// Barycentric weights of p in (a, b, c), each from its own sub-triangle so
/// that a point on an edge gets an exact zero there; false for zero area.
bool barycentricWeights(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, const Eigen::Vector2d& p, Eigen::Vector3d& weights)
{
  const double area = cross(b - a, c - a);
  if (area == 0.0)
  {
    return false;
  }
  weights << cross(b - p, c - p), cross(c - p, a - p), cross(a - p, b - p);
  weights /= area;
  return true;
}
} // namespace

PlanarLocator::PlanarLocator(const Points2& uv, const Triangles& F)
  : uv_(uv)
  , triangles_(F)
{
  if (F.rows() == 0)
  {
    throw Error("planar point location needs at least one triangle");
  }
  if (!uv.allFinite())
  {
    throw Error("planar point location: a planar position is not finite");
  }
  lower_ = uv.colwise().minCoeff().transpose();
  upper_ = uv.colwise().maxCoeff().transpose();
  const Eigen::Vector2d extent = upper_ - lower_;
  const double count = static_cast<double>(F.rows());
  // About one square cell per triangle; the second bound keeps a sliver-thin
  // bounding box from asking for more cells than triangles along its length.
  cellSize_ = std::max(std::sqrt(extent.prod() / count), extent.maxCoeff() / count);
  if (!(cellSize_ > 0.0))
  {
    cellSize_ = 1.0;
  }
  columns_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cellSize_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cellSize_)));

  // Two passes over the triangles' cell ranges: count, then fill (CSR).
  const auto forEachCellOf = [this](int t, auto&& fn)
  {
    Eigen::Vector2d low = uv_.row(triangles_(t, 0)).transpose();
    Eigen::Vector2d high = low;
    for (int k = 1; k < 3; ++k)
    {
      low = low.cwiseMin(uv_.row(triangles_(t, k)).transpose());
      high = high.cwiseMax(uv_.row(triangles_(t, k)).transpose());
    }
    const Eigen::Vector2i first = cellOf(low);
    const Eigen::Vector2i last = cellOf(high);
    for (int j = first.y(); j <= last.y(); ++j)
    {
      for (int i = first.x(); i <= last.x(); ++i)
      {
        fn(cellIndex(i, j));
      }
    }
  };
  cellStart_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (int t = 0; t < F.rows(); ++t)
  {
    forEachCellOf(t, [this](int cell) { ++cellStart_[cell + 1]; });
  }
  std::partial_sum(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
  cellTriangles_.resize(cellStart_.back());
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (int t = 0; t < F.rows(); ++t)
  {
    forEachCellOf(t, [&](int cell) { cellTriangles_[fill[cell]++] = t; });
  }
}

Eigen::Vector2i PlanarLocator::cellOf(const Eigen::Vector2d& p) const
{
  const Eigen::Vector2d scaled = (p - lower_) / cellSize_;
  // Clamped in double first: points far outside must not overflow the cast.
  const double i = std::clamp(std::floor(scaled.x()), 0.0, static_cast<double>(columns_ - 1));
  const double j = std::clamp(std::floor(scaled.y()), 0.0, static_cast<double>(rows_ - 1));
  return {static_cast<int>(i), static_cast<int>(j)};
}

template <typename Fn>
void PlanarLocator::forEachInCell(int i, int j, Fn&& fn) const
{
  if (i < 0 || j < 0 || i >= columns_ || j >= rows_)
  {
    return;
  }
  const int cell = cellIndex(i, j);
  for (int k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
  {
    fn(cellTriangles_[k]);
  }
}

PlanarLocation PlanarLocator::locate(const Eigen::Vector2d& p) const
{
  if (!p.allFinite())
  {
    throw Error("planar point location: the query point is not finite");
  }
  const Eigen::Vector2i cell = cellOf(p);
  PlanarLocation best;
  double bestSmallest = -std::numeric_limits<double>::infinity();
  forEachInCell(cell.x(), cell.y(),
    [&](int t)
    {
      Eigen::Vector3d weights;
      if (barycentricWeights(uv_.row(triangles_(t, 0)), uv_.row(triangles_(t, 1)),
            uv_.row(triangles_(t, 2)), p, weights) &&
        weights.minCoeff() > bestSmallest)
      {
        bestSmallest = weights.minCoeff();
        best.triangle = t;
        best.barycentric = weights;
      }
    });
  if (best.triangle >= 0 && bestSmallest >= -insideTolerance)
  {
    best.barycentric = best.barycentric.cwiseMax(0.0);
    best.barycentric /= best.barycentric.sum();
    best.inside = true;
    return best;
  }
  return closest(p);
}

PlanarLocation PlanarLocator::closest(const Eigen::Vector2d& p) const
{
  const Eigen::Vector3d query(p.x(), p.y(), 0.0);
  const auto corner = [this](int t, int k)
  { return Eigen::Vector3d(uv_(triangles_(t, k), 0), uv_(triangles_(t, k), 1), 0.0); };
  PlanarLocation best;
  best.distance = std::numeric_limits<double>::infinity();
  const auto test = [&](int t)
  {
    Eigen::Vector3d weights;
    const Eigen::Vector3d x =
      closestPointOnTriangle(query, corner(t, 0), corner(t, 1), corner(t, 2), &weights);
    const double distance = (x - query).norm();
    if (distance < best.distance || (distance == best.distance && t < best.triangle))
    {
      best.triangle = t;
      best.barycentric = weights;
      best.distance = distance;
    }
  };
  // Cells of ring r + 1 are at least r cells away from the query's cell, and
  // from the query itself: a point outside the grid is farther from every
  // cell than its projection on the grid, which lies in the query's cell.
  const Eigen::Vector2i centre = cellOf(p);
  const int rings = std::max(columns_, rows_);
  for (int r = 0; r <= rings; ++r)
  {
    for (int i = centre.x() - r; i <= centre.x() + r; ++i)
    {
      forEachInCell(i, centre.y() - r, test);
      if (r > 0)
      {
        forEachInCell(i, centre.y() + r, test);
      }
    }
    for (int j = centre.y() - r + 1; j < centre.y() + r; ++j)
    {
      forEachInCell(centre.x() - r, j, test);
      forEachInCell(centre.x() + r, j, test);
    }
    if (best.triangle >= 0 && best.distance <= r * cellSize_)
    {
      break;
    }
  }
  best.inside = false;
  return best;
}

} // namespace densecorr
