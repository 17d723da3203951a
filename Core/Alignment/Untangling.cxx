// SPDX-License-Identifier: GPL-3.0-or-later
#include "Untangling.h"

#include "FoldRepair.h"
#include "densecorr/Geometry.h"
#include "densecorr/HalfedgeTopology.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>

namespace densecorr
{

namespace
{
/// The share of the area term in the energy (the paper's theta).
constexpr double areaShare = 1.0 / 128.0;
/// Minimisations of the regularised energy, and L-BFGS steps in each: the
/// folds at the reflex corners of the cow's and the bull's slit parts came
/// undone in 20 to 55 rounds, and 40 steps a round untangled them as 300 did,
/// in a tenth of the time.
constexpr int maxRounds = 100;
constexpr int maxSteps = 40;
/// The sequence is given up when the regularisation has not halved in this
/// many rounds: a fold that the pinned boundary forces keeps it up (it fell
/// by a factor of 3 or more every 15 rounds where the folds came undone).
constexpr int stallRounds = 15;
/// Corrections L-BFGS keeps.
constexpr int memory = 8;
/// A round ends the sequence once nothing folds and it lowered the energy
/// by less than this share.
constexpr double settled = 1e-3;

/// Rings of vertices round the folds that move: the folds at reflex corners
/// are local, and the whole of a 20k-triangle part cost 0.15 s a round.
constexpr int movingRings = 12;

/// Whether a flipped triangle has its three corners pinned.
bool pinnedFold(const Triangles& F, const Points2& uv, const std::vector<bool>& pinned)
{
  for (int f = 0; f < F.rows(); ++f)
  {
    if (pinned[F(f, 0)] && pinned[F(f, 1)] && pinned[F(f, 2)] && isFlipped(F, uv, f))
    {
      return true;
    }
  }
  return false;
}

/// Per triangle: the inverse of its shape's edge matrix, and its weight
/// (the shape's area).
struct ShapeOfTriangle
{
  Eigen::Matrix2d inverseEdges;
  double weight = 0.0;
};

Eigen::Matrix2d edgeMatrix(const Triangles& F, const Points2& uv, int f)
{
  Eigen::Matrix2d edges;
  edges.col(0) = (uv.row(F(f, 1)) - uv.row(F(f, 0))).transpose();
  edges.col(1) = (uv.row(F(f, 2)) - uv.row(F(f, 0))).transpose();
  return edges;
}

/// The smallest area of a shape triangle, as a share of the mean: each term
/// of the energy is weighted by its shape's area, so the triangles that a
/// flattening shrinks to nothing (a finger without a landmark at its tip,
/// at 1e-4 of the mean and less) weigh nothing, and their folds did not
/// come undone in 400 rounds on the man's part against Homer. At 1% both of
/// his parts untangle in the default rounds, and such a triangle aims at
/// 1% of the mean area, no more.
constexpr double smallestShapeShare = 0.01;

/// The shapes, scaled to the area that the pinned boundary encloses (the
/// sum of the signed areas of any map with that boundary), and those below
/// smallestShapeShare of the mean scaled up to it; a shape triangle of next
/// to no area is replaced by a right isosceles one of the mean area, so
/// that the energy stays finite.
std::vector<ShapeOfTriangle> shapesOf(const Triangles& F, const Points2& shape, double area)
{
  double shapeArea = 0.0;
  for (int f = 0; f < F.rows(); ++f)
  {
    shapeArea += std::abs(signedArea(F, shape, f));
  }
  const double scale = std::sqrt(area / shapeArea);
  const double mean = area / static_cast<double>(F.rows());
  std::vector<ShapeOfTriangle> shapes(F.rows());
  for (int f = 0; f < F.rows(); ++f)
  {
    Eigen::Matrix2d edges = scale * edgeMatrix(F, shape, f);
    const double doubleArea = std::abs(edges.determinant());
    if (doubleArea < 1e-10 * 2.0 * mean)
    {
      edges = std::sqrt(2.0 * mean) * Eigen::Matrix2d::Identity();
    }
    else if (doubleArea < smallestShapeShare * 2.0 * mean)
    {
      edges *= std::sqrt(smallestShapeShare * 2.0 * mean / doubleArea);
    }
    shapes[f] = {edges.inverse(), 0.5 * std::abs(edges.determinant())};
  }
  return shapes;
}

/// The regularised energy of the paper over the free coordinates x (vertex
/// v's at 2 free(v), 2 free(v) + 1), the pinned ones held in `uv`.
class UntanglingEnergy
{
public:
  /// moving: the vertices that x holds; the others keep their place in uv.
  UntanglingEnergy(const Triangles& F, const Points2& shape, const std::vector<bool>& moving,
    const Points2& uv, double area)
    : F_(F)
    , shapes_(shapesOf(F, shape, area))
    , freeOfVertex_(moving.size(), -1)
    , uv_(uv)
  {
    for (std::size_t v = 0; v < moving.size(); ++v)
    {
      if (moving[v])
      {
        freeOfVertex_[v] = static_cast<int>(vertexOfFree_.size());
        vertexOfFree_.push_back(static_cast<int>(v));
      }
    }
    for (int f = 0; f < F.rows(); ++f)
    {
      if (moving[F(f, 0)] || moving[F(f, 1)] || moving[F(f, 2)])
      {
        active_.push_back(f);
      }
    }
  }

  Eigen::VectorXd coordinates() const
  {
    Eigen::VectorXd x(2 * vertexOfFree_.size());
    for (std::size_t i = 0; i < vertexOfFree_.size(); ++i)
    {
      x.segment<2>(2 * i) = uv_.row(vertexOfFree_[i]).transpose();
    }
    return x;
  }

  /// The positions with the free vertices at x; called at every evaluation,
  /// so it visits the free vertices only, not the whole part.
  const Points2& positions(const Eigen::VectorXd& x)
  {
    for (std::size_t i = 0; i < vertexOfFree_.size(); ++i)
    {
      uv_.row(vertexOfFree_[i]) = x.segment<2>(2 * i).transpose();
    }
    return uv_;
  }

  /// The smallest ratio of a moving triangle's area to its shape's.
  double smallestDeterminant(const Eigen::VectorXd& x)
  {
    positions(x);
    double smallest = std::numeric_limits<double>::infinity();
    for (const int f : active_)
    {
      smallest =
        std::min(smallest, (edgeMatrix(F_, uv_, f) * shapes_[f].inverseEdges).determinant());
    }
    return smallest;
  }

  double value(const Eigen::VectorXd& x, double epsilon, Eigen::VectorXd& gradient)
  {
    positions(x);
    gradient.setZero(x.size());
    double energy = 0.0;
    for (const int f : active_)
    {
      energy += addTriangle(f, epsilon, gradient);
    }
    return energy;
  }

private:
  /// Triangle f's term, its gradient added to `gradient`.
  double addTriangle(int f, double epsilon, Eigen::VectorXd& gradient) const
  {
    const ShapeOfTriangle& shape = shapes_[f];
    const Eigen::Matrix2d J = edgeMatrix(F_, uv_, f) * shape.inverseEdges;
    const double det = J.determinant();
    const double root = std::sqrt(epsilon * epsilon + det * det);
    const double chi = 0.5 * (det + root);
    const double chiSlope = chi / root;
    const double trace = J.squaredNorm();
    Eigen::Matrix2d cofactor;
    cofactor << J(1, 1), -J(1, 0), -J(0, 1), J(0, 0);
    const Eigen::Matrix2d shapeGradient =
      2.0 * J / chi - (trace * chiSlope / (chi * chi)) * cofactor;
    const Eigen::Matrix2d areaGradient =
      (2.0 * det / chi - (det * det + 1.0) * chiSlope / (chi * chi)) * cofactor;
    const Eigen::Matrix2d edgeGradient = shape.weight *
      ((1.0 - areaShare) * shapeGradient + areaShare * areaGradient) *
      shape.inverseEdges.transpose();
    const Eigen::Vector2d corner[3] = {
      -edgeGradient.col(0) - edgeGradient.col(1), edgeGradient.col(0), edgeGradient.col(1)};
    for (int k = 0; k < 3; ++k)
    {
      const int free = freeOfVertex_[F_(f, k)];
      if (free >= 0)
      {
        gradient.segment<2>(2 * free) += corner[k];
      }
    }
    return shape.weight * ((1.0 - areaShare) * trace / chi + areaShare * (det * det + 1.0) / chi);
  }

  const Triangles& F_;
  std::vector<ShapeOfTriangle> shapes_;
  std::vector<int> freeOfVertex_;
  std::vector<int> vertexOfFree_;
  /// The triangles with a corner that moves.
  std::vector<int> active_;
  Points2 uv_;
};

using Corrections = std::deque<std::pair<Eigen::VectorXd, Eigen::VectorXd>>;

/// L-BFGS's direction, -H gradient, by the two-loop recursion over the
/// corrections (s, y) kept, oldest first.
Eigen::VectorXd lbfgsDirection(const Corrections& corrections, const Eigen::VectorXd& gradient)
{
  Eigen::VectorXd direction = -gradient;
  std::vector<double> alphas(corrections.size());
  for (std::size_t i = corrections.size(); i-- > 0;)
  {
    const auto& [s, y] = corrections[i];
    alphas[i] = s.dot(direction) / s.dot(y);
    direction -= alphas[i] * y;
  }
  direction *= corrections.empty() ? 1.0 / gradient.norm()
                                   : corrections.back().first.dot(corrections.back().second) /
      corrections.back().second.squaredNorm();
  for (std::size_t i = 0; i < corrections.size(); ++i)
  {
    const auto& [s, y] = corrections[i];
    direction += (alphas[i] - y.dot(direction) / s.dot(y)) * s;
  }
  return direction;
}

/// Minimises the energy at `epsilon` from x by L-BFGS with a backtracking
/// line search; returns the energy at the new x.
double minimise(UntanglingEnergy& energy, double epsilon, Eigen::VectorXd& x)
{
  Eigen::VectorXd gradient;
  double value = energy.value(x, epsilon, gradient);
  Corrections corrections;
  Eigen::VectorXd nextGradient;
  for (int step = 0; step < maxSteps && gradient.lpNorm<Eigen::Infinity>() > 1e-12; ++step)
  {
    const Eigen::VectorXd direction = lbfgsDirection(corrections, gradient);
    const double slope = gradient.dot(direction);
    if (slope >= 0.0)
    {
      corrections.clear();
      continue;
    }
    double length = 1.0;
    Eigen::VectorXd next = x + direction;
    double nextValue = energy.value(next, epsilon, nextGradient);
    while (!(nextValue <= value + 1e-4 * length * slope) && length > 1e-12)
    {
      length *= 0.5;
      next = x + length * direction;
      nextValue = energy.value(next, epsilon, nextGradient);
    }
    if (!(nextValue < value))
    {
      break;
    }
    corrections.emplace_back(next - x, nextGradient - gradient);
    if (static_cast<int>(corrections.size()) > memory)
    {
      corrections.pop_front();
    }
    const double decrease = value - nextValue;
    x = std::move(next);
    gradient = nextGradient;
    value = nextValue;
    if (decrease <= 1e-12 * std::abs(value))
    {
      break;
    }
  }
  return value;
}
/// The free vertices within movingRings rings of a flipped triangle's corners.
std::vector<bool> nearFolds(const Triangles& F, const Points2& uv, const std::vector<bool>& pinned)
{
  const auto around = vertexNeighbours(F, static_cast<int>(uv.rows()));
  std::vector<bool> reached(uv.rows(), false);
  const std::set<int> corners = foldedCorners(F, uv);
  std::vector<int> ring(corners.begin(), corners.end());
  for (const int v : ring)
  {
    reached[v] = true;
  }
  for (int r = 0; r < movingRings && !ring.empty(); ++r)
  {
    std::vector<int> next;
    for (const int v : ring)
    {
      for (const int w : around[v])
      {
        if (!reached[w])
        {
          reached[w] = true;
          next.push_back(w);
        }
      }
    }
    ring = std::move(next);
  }
  for (std::size_t v = 0; v < reached.size(); ++v)
  {
    reached[v] = reached[v] && !pinned[v];
  }
  return reached;
}
} // namespace

int untangle(const Triangles& F, const Points2& shape, const std::vector<bool>& pinned, Points2& uv)
{
  const double area = totalSignedArea(F, uv);
  if (!(area > 0.0) || pinnedFold(F, uv, pinned))
  {
    return countFlipped(F, uv);
  }
  UntanglingEnergy energy(F, shape, nearFolds(F, uv, pinned), uv, area);
  Eigen::VectorXd x = energy.coordinates();
  Eigen::VectorXd gradient;
  double smallest = energy.smallestDeterminant(x);
  std::vector<double> epsilons{std::sqrt(1e-12 + 0.04 * std::pow(std::min(smallest, 0.0), 2))};
  double value = energy.value(x, epsilons.back(), gradient);
  for (int round = 0; round < maxRounds; ++round)
  {
    const double epsilon = epsilons.back();
    const double previous = value;
    value = minimise(energy, epsilon, x);
    smallest = energy.smallestDeterminant(x);
    const bool settledUnfolded = smallest > 0.0 && std::abs(previous - value) <= settled * value &&
      countFlipped(F, energy.positions(x)) == 0;
    const bool stalled = round >= stallRounds && epsilon > 0.5 * epsilons[round - stallRounds];
    if (settledUnfolded || stalled)
    {
      break;
    }
    // The paper's update: the regularisation falls as fast as the energy
    // and the smallest area ratio allow.
    const double sigma = std::max(1.0 - value / previous, 0.1);
    const double mu = (1.0 - sigma) * 0.5 * (smallest + std::hypot(epsilon, smallest));
    epsilons.push_back(smallest < mu ? 2.0 * std::sqrt(mu * (mu - smallest)) : 1e-13);
  }
  const Points2& untangled = energy.positions(x);
  const int flipped = countFlipped(F, untangled);
  if (flipped == 0)
  {
    uv = untangled;
  }
  return flipped;
}

} // namespace densecorr
