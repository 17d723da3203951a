// SPDX-License-Identifier: GPL-3.0-or-later
#include "CageSplit.h"

#include "densecorr/Geometry.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

namespace densecorr
{

namespace
{
/// A corner closer to a cage edge's line than this, relative to the edge's
/// length, lies on it: points an earlier step put on a cage edge stay on it
/// up to round-off, and must not be cut again a hair away from themselves.
constexpr double onCageEdge = 1e-10;

/// A corner of a piece: a point and its weights on the origin's corners.
struct Corner
{
  int id;
  Eigen::Vector3d weights;
};
using Piece = std::array<Corner, 3>;

/// A convex polygon as a cycle of corners; label[i] names the line that
/// edge i (corner i to i + 1) lies on, so equal labels mean collinear edges.
struct Polygon
{
  std::vector<Corner> corners;
  std::vector<int> label;
};

/// Triangulates a convex polygon by cutting ears at true corners only, so
/// that no piece is degenerate even where many of its corners are collinear
/// (the points along one side of a split triangle). False when no ear fits.
bool clipEars(Polygon polygon, int& freshLabel, std::vector<Piece>& pieces)
{
  while (polygon.corners.size() > 3)
  {
    const int m = static_cast<int>(polygon.corners.size());
    bool clipped = false;
    for (int i = 0; i < m && !clipped; ++i)
    {
      const int before = polygon.label[(i + m - 2) % m];
      const int in = polygon.label[(i + m - 1) % m];
      const int out = polygon.label[i];
      const int after = polygon.label[(i + 1) % m];
      // An ear needs a turn at corner i, and its chord must not lie on a
      // line of the rest (which would leave that rest flat).
      if (in == out || before == out || before == after || in == after)
      {
        continue;
      }
      pieces.push_back(
        {polygon.corners[(i + m - 1) % m], polygon.corners[i], polygon.corners[(i + 1) % m]});
      polygon.label[(i + m - 1) % m] = freshLabel++;
      polygon.corners.erase(polygon.corners.begin() + i);
      polygon.label.erase(polygon.label.begin() + i);
      clipped = true;
    }
    if (!clipped)
    {
      return false;
    }
  }
  const auto& l = polygon.label;
  if (l[0] == l[1] || l[1] == l[2] || l[0] == l[2])
  {
    return false;
  }
  pieces.push_back({polygon.corners[0], polygon.corners[1], polygon.corners[2]});
  return true;
}

/// Splits a polygon along its chord between corners i < j.
std::array<Polygon, 2> splitPolygon(const Polygon& polygon, int i, int j, int chordLabel)
{
  const int m = static_cast<int>(polygon.corners.size());
  std::array<Polygon, 2> halves;
  for (int k = i; k <= j; ++k)
  {
    halves[0].corners.push_back(polygon.corners[k]);
    halves[0].label.push_back(k < j ? polygon.label[k] : chordLabel);
  }
  for (int k = j; k != i; k = (k + 1) % m)
  {
    halves[1].corners.push_back(polygon.corners[k]);
    halves[1].label.push_back(polygon.label[k]);
  }
  halves[1].corners.push_back(polygon.corners[i]);
  halves[1].label.push_back(chordLabel);
  return halves;
}

/// A point the split adds where a part edge crosses a cage edge.
struct NewPoint
{
  Eigen::RowVector2d uv;
  Eigen::RowVector2d moved;
  EdgePoint edge;
  int origin;
  Eigen::Vector3d weights;
};

std::int64_t edgeKey(int a, int b)
{
  return (static_cast<std::int64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

/// The points and chords of one attempt at splitting: the cage edges across
/// the triangles to cut, and where they cross the part's edges.
class SplitPlan
{
public:
  SplitPlan(const PartRefinement& part, const CageStep& cage, const Points2& moved)
    : part_(part)
    , cage_(cage)
    , moved_(moved)
  {
  }

  /// Registers where the cage edges cross triangle f and the chords they cut
  /// through it; false for a crossing too degenerate to cut.
  bool cut(int f);

  /// Triangle f split at the points on its sides and along its chords.
  std::optional<std::vector<Piece>> pieces(int f);

  /// Whether a piece keeps positive area before and after the step.
  bool keepsOrientation(const Piece& piece) const;

  /// The part edges (lo, hi) that received points.
  std::vector<std::pair<int, int>> splitEdges() const;

  const std::vector<NewPoint>& points() const { return points_; }

private:
  /// Triangle f as a polygon with the points on its sides.
  Polygon sidePolygon(int f) const;
  Eigen::RowVector2d before(int id) const;
  Eigen::RowVector2d after(int id) const;
  /// The point where cage edge e crosses part edge (lo, hi) of triangle f
  /// (cut from corner k to k + 1), or -1 when it passes beyond the edge's ends.
  int crossing(int f, int k, int e, const double distance[3]);

  const PartRefinement& part_;
  const CageStep& cage_;
  const Points2& moved_;
  std::vector<NewPoint> points_;
  std::map<std::array<int, 3>, int> pointOfCrossing_;
  /// Per part edge (lo, hi): its points, by ratio from lo.
  std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> pointsOnEdge_;
  std::map<int, std::vector<std::pair<int, int>>> chords_;
};

Eigen::RowVector2d SplitPlan::before(int id) const
{
  const int n = static_cast<int>(part_.uv.rows());
  return id < n ? Eigen::RowVector2d(part_.uv.row(id)) : points_[id - n].uv;
}

Eigen::RowVector2d SplitPlan::after(int id) const
{
  const int n = static_cast<int>(part_.uv.rows());
  return id < n ? Eigen::RowVector2d(moved_.row(id)) : points_[id - n].moved;
}

int SplitPlan::crossing(int f, int k, int e, const double distance[3])
{
  const int a = part_.triangles(f, k);
  const int b = part_.triangles(f, (k + 1) % 3);
  const bool forward = a < b;
  const int lo = forward ? a : b;
  const int hi = forward ? b : a;
  const auto known = pointOfCrossing_.find({lo, hi, e});
  if (known != pointOfCrossing_.end())
  {
    return known->second;
  }
  // Computed from (lo, hi) whichever triangle asks, so both agree bitwise.
  const double dLo = distance[forward ? k : (k + 1) % 3];
  const double dHi = distance[forward ? (k + 1) % 3 : k];
  const double s = dLo / (dLo - dHi);
  const Eigen::RowVector2d x = part_.uv.row(lo) + s * (part_.uv.row(hi) - part_.uv.row(lo));
  const auto [from, to] = cage_.edges[e];
  const Eigen::RowVector2d c = cage_.before.row(from);
  const Eigen::RowVector2d d = cage_.before.row(to);
  const double ratio = (x - c).dot(d - c) / (d - c).squaredNorm();
  if (ratio <= onCageEdge || ratio >= 1.0 - onCageEdge)
  {
    pointOfCrossing_[{lo, hi, e}] = -1;
    return -1;
  }
  const double t = forward ? s : 1.0 - s;
  const Eigen::Matrix3d& W = part_.cornerWeights[f];
  NewPoint point{x, (1.0 - ratio) * cage_.after.row(from) + ratio * cage_.after.row(to),
    {from, to, ratio}, part_.origin[f],
    (1.0 - t) * W.row(k).transpose() + t * W.row((k + 1) % 3).transpose()};
  const int id = static_cast<int>(part_.uv.rows() + points_.size());
  points_.push_back(point);
  pointOfCrossing_[{lo, hi, e}] = id;
  pointsOnEdge_[{lo, hi}].emplace_back(s, id);
  return id;
}

bool SplitPlan::cut(int f)
{
  Eigen::RowVector2d corner[3];
  for (int k = 0; k < 3; ++k)
  {
    corner[k] = part_.uv.row(part_.triangles(f, k));
  }
  const Eigen::RowVector2d low = corner[0].cwiseMin(corner[1]).cwiseMin(corner[2]);
  const Eigen::RowVector2d high = corner[0].cwiseMax(corner[1]).cwiseMax(corner[2]);
  for (int e = 0; e < static_cast<int>(cage_.edges.size()); ++e)
  {
    const Eigen::RowVector2d c = cage_.before.row(cage_.edges[e][0]);
    const Eigen::RowVector2d d = cage_.before.row(cage_.edges[e][1]);
    if ((c.cwiseMax(d).array() < low.array()).any() || (c.cwiseMin(d).array() > high.array()).any())
    {
      continue;
    }
    const double length = (d - c).norm();
    double distance[3];
    int side[3];
    for (int k = 0; k < 3; ++k)
    {
      distance[k] = cross(d - c, corner[k] - c) / length;
      side[k] = std::abs(distance[k]) <= onCageEdge * length ? 0 : (distance[k] > 0.0 ? 1 : -1);
    }
    std::vector<int> ends;
    for (int k = 0; k < 3; ++k)
    {
      const double along = (corner[k] - c).dot(d - c) / (length * length);
      if (side[k] == 0 && along >= -onCageEdge && along <= 1.0 + onCageEdge)
      {
        ends.push_back(part_.triangles(f, k));
      }
      if (side[k] * side[(k + 1) % 3] < 0)
      {
        const int id = crossing(f, k, e, distance);
        if (id >= 0)
        {
          ends.push_back(id);
        }
      }
    }
    const int n = static_cast<int>(part_.uv.rows());
    if (ends.size() > 2)
    {
      return false;
    }
    // Two corners on the edge: it runs along a side, which cuts nothing.
    if (ends.size() == 2 && (ends[0] >= n || ends[1] >= n))
    {
      chords_[f].emplace_back(ends[0], ends[1]);
    }
  }
  return true;
}

Polygon SplitPlan::sidePolygon(int f) const
{
  Polygon whole;
  const Eigen::Matrix3d& W = part_.cornerWeights[f];
  for (int k = 0; k < 3; ++k)
  {
    const int a = part_.triangles(f, k);
    const int b = part_.triangles(f, (k + 1) % 3);
    whole.corners.push_back({a, W.row(k).transpose()});
    whole.label.push_back(k);
    const auto on = pointsOnEdge_.find({std::min(a, b), std::max(a, b)});
    if (on == pointsOnEdge_.end())
    {
      continue;
    }
    std::vector<std::pair<double, int>> along;
    for (const auto& [s, id] : on->second)
    {
      along.emplace_back(a < b ? s : 1.0 - s, id);
    }
    std::sort(along.begin(), along.end());
    for (const auto& [t, id] : along)
    {
      whole.corners.push_back(
        {id, (1.0 - t) * W.row(k).transpose() + t * W.row((k + 1) % 3).transpose()});
      whole.label.push_back(k);
    }
  }
  return whole;
}

/// Splits whichever of `polygons` has both p and q as corners along p-q;
/// false when none has.
bool splitAtChord(std::vector<Polygon>& polygons, int p, int q, int& freshLabel)
{
  for (std::size_t g = 0; g < polygons.size(); ++g)
  {
    const auto& corners = polygons[g].corners;
    const auto at = [&](int id)
    {
      return static_cast<int>(
        std::find_if(corners.begin(), corners.end(), [id](const Corner& c) { return c.id == id; }) -
        corners.begin());
    };
    const int i = at(p);
    const int j = at(q);
    const int m = static_cast<int>(corners.size());
    if (i < m && j < m)
    {
      auto halves = splitPolygon(polygons[g], std::min(i, j), std::max(i, j), freshLabel++);
      polygons[g] = std::move(halves[0]);
      polygons.push_back(std::move(halves[1]));
      return true;
    }
  }
  return false;
}

std::optional<std::vector<Piece>> SplitPlan::pieces(int f)
{
  std::vector<Polygon> polygons{sidePolygon(f)};
  int freshLabel = 3;
  for (const auto& [p, q] : chords_[f])
  {
    if (!splitAtChord(polygons, p, q, freshLabel))
    {
      return std::nullopt;
    }
  }
  std::vector<Piece> result;
  for (const Polygon& polygon : polygons)
  {
    if (!clipEars(polygon, freshLabel, result))
    {
      return std::nullopt;
    }
  }
  return result;
}

bool SplitPlan::keepsOrientation(const Piece& piece) const
{
  return isCounterClockwise(before(piece[0].id), before(piece[1].id), before(piece[2].id)) &&
    isCounterClockwise(after(piece[0].id), after(piece[1].id), after(piece[2].id));
}

std::vector<std::pair<int, int>> SplitPlan::splitEdges() const
{
  std::vector<std::pair<int, int>> edges;
  for (const auto& entry : pointsOnEdge_)
  {
    edges.push_back(entry.first);
  }
  return edges;
}

/// Replaces each split triangle by its pieces (the first in its place) and
/// appends the new points.
void commit(PartRefinement& part, const SplitPlan& plan,
  const std::map<int, std::vector<Piece>>& pieces, std::vector<EdgePoint>& added)
{
  const Eigen::Index n = part.uv.rows();
  const auto& points = plan.points();
  part.uv.conservativeResize(n + static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t p = 0; p < points.size(); ++p)
  {
    part.uv.row(n + static_cast<Eigen::Index>(p)) = points[p].uv;
    part.pointOrigin.push_back(points[p].origin);
    part.pointWeights.push_back(points[p].weights);
    added.push_back(points[p].edge);
  }
  Eigen::Index extra = 0;
  for (const auto& entry : pieces)
  {
    extra += static_cast<Eigen::Index>(entry.second.size()) - 1;
  }
  Eigen::Index next = part.triangles.rows();
  part.triangles.conservativeResize(next + extra, 3);
  for (const auto& [f, list] : pieces)
  {
    for (std::size_t i = 0; i < list.size(); ++i)
    {
      const Eigen::Index row = i == 0 ? f : next++;
      Eigen::Matrix3d weights;
      for (int k = 0; k < 3; ++k)
      {
        part.triangles(row, k) = list[i][k].id;
        weights.row(k) = list[i][k].weights.transpose();
      }
      if (i == 0)
      {
        part.cornerWeights[f] = weights;
        continue;
      }
      part.origin.push_back(part.origin[f]);
      part.cornerWeights.push_back(weights);
      part.foldedBefore.push_back(false);
    }
  }
}
} // namespace

PartRefinement::PartRefinement(const Triangles& F, const Points2& points)
  : triangles(F)
  , uv(points)
  , origin(F.rows())
  , cornerWeights(F.rows(), Eigen::Matrix3d::Identity())
  , foldedBefore(F.rows())
{
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    origin[f] = static_cast<int>(f);
    foldedBefore[f] = isFlipped(F, uv, static_cast<int>(f));
  }
}

int PartRefinement::splitCount() const
{
  std::vector<int> pieces(origin.size(), 0);
  int split = 0;
  for (const int o : origin)
  {
    split += ++pieces[o] == 2 ? 1 : 0;
  }
  return split;
}

namespace
{
/// The triangle of each half-edge (tail, head), by edgeKey.
std::unordered_map<std::int64_t, int> trianglesOfHalfEdges(const Triangles& triangles)
{
  std::unordered_map<std::int64_t, int> triangleOfHalfEdge;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      triangleOfHalfEdge[edgeKey(triangles(f, k), triangles(f, (k + 1) % 3))] = static_cast<int>(f);
    }
  }
  return triangleOfHalfEdge;
}

/// The triangles cut through and those on either side of an edge that
/// received points.
std::set<int> touchedTriangles(const SplitPlan& plan, const std::set<int>& cutThrough,
  const std::unordered_map<std::int64_t, int>& triangleOfHalfEdge)
{
  std::set<int> touched = cutThrough;
  for (const auto& [lo, hi] : plan.splitEdges())
  {
    for (const auto key : {edgeKey(lo, hi), edgeKey(hi, lo)})
    {
      const auto f = triangleOfHalfEdge.find(key);
      if (f != triangleOfHalfEdge.end())
      {
        touched.insert(f->second);
      }
    }
  }
  return touched;
}
} // namespace

bool splitAlongCage(PartRefinement& part, const CageStep& cage, const Points2& moved,
  const std::vector<int>& folding, std::vector<EdgePoint>& added)
{
  const auto triangleOfHalfEdge = trianglesOfHalfEdges(part.triangles);
  // Cut the folding triangles along the cage; a neighbour that folds with
  // the points it receives is cut too, ring by ring, until nothing folds.
  SplitPlan plan(part, cage, moved);
  std::set<int> cutThrough;
  std::vector<int> toCut = folding;
  while (!toCut.empty())
  {
    for (const int f : toCut)
    {
      if (part.foldedBefore[f] || !plan.cut(f))
      {
        return false;
      }
      cutThrough.insert(f);
    }
    toCut.clear();
    std::map<int, std::vector<Piece>> pieces;
    for (const int f : touchedTriangles(plan, cutThrough, triangleOfHalfEdge))
    {
      const auto split = plan.pieces(f);
      const bool fits = split && !part.foldedBefore[f] &&
        std::all_of(split->begin(), split->end(),
          [&](const Piece& piece) { return plan.keepsOrientation(piece); });
      if (fits)
      {
        pieces[f] = *split;
      }
      else if (cutThrough.count(f) || part.foldedBefore[f])
      {
        return false;
      }
      else
      {
        // Its points alone fold it: cut it along the cage as well.
        toCut.push_back(f);
      }
    }
    if (toCut.empty())
    {
      commit(part, plan, pieces, added);
    }
  }
  return true;
}

} // namespace densecorr
