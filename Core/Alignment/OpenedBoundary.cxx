// SPDX-License-Identifier: GPL-3.0-or-later
#include "OpenedBoundary.h"

#include "densecorr/Geometry.h"

#include <cmath>

namespace densecorr
{

Points2 openedPolygon(const Points2& corners, double share)
{
  const Eigen::Index n = corners.rows();
  Eigen::VectorXd length(n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    length[i] = (corners.row((i + 1) % n) - corners.row(i)).norm();
  }
  const double perimeter = length.sum();
  if (n < 3 || !(perimeter > 0.0))
  {
    return corners;
  }
  Points2 opened(n, 2);
  opened.row(0) = corners.row(0);
  const Eigen::RowVector2d first = corners.row(1 % n) - corners.row(0);
  double direction = std::atan2(first.y(), first.x());
  for (Eigen::Index i = 0; i + 1 < n; ++i)
  {
    opened.row(i + 1) =
      opened.row(i) + length[i] * Eigen::RowVector2d(std::cos(direction), std::sin(direction));
    // The turn at corner i + 1, from edge i to edge i + 1.
    const Eigen::RowVector2d in = corners.row(i + 1) - corners.row(i);
    const Eigen::RowVector2d out = corners.row((i + 2) % n) - corners.row(i + 1);
    const double own = std::atan2(cross(in, out), in.dot(out));
    const double circle = pi * (length[i] + length[i + 1]) / perimeter;
    direction += (1.0 - share) * own + share * circle;
  }
  const Eigen::RowVector2d gap = opened.row(n - 1) +
    length[n - 1] * Eigen::RowVector2d(std::cos(direction), std::sin(direction)) - opened.row(0);
  double along = 0.0;
  for (Eigen::Index i = 1; i < n; ++i)
  {
    along += length[i - 1];
    opened.row(i) -= (along / perimeter) * gap;
  }
  return opened;
}

} // namespace densecorr
