// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/CageDeformer.h"

#include "CageSplit.h"
#include "FoldRepair.h"
#include "densecorr/ClosestPoint.h"
#include "densecorr/Geometry.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceInfo = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

Point toPoint(const Eigen::RowVector2d& x)
{
  return Point(x.x(), x.y());
}

/// Marks the faces inside the constrained boundary (info 1) and outside (0),
/// by crossing constraints from the infinite face.
void markDomain(CDT& cdt)
{
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
  {
    f->info() = -1;
  }
  std::deque<std::pair<CDT::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  while (!queue.empty())
  {
    const auto [face, level] = queue.front();
    queue.pop_front();
    if (face->info() >= 0)
    {
      continue;
    }
    face->info() = level;
    for (int i = 0; i < 3; ++i)
    {
      const auto neighbour = face->neighbor(i);
      if (neighbour->info() < 0)
      {
        queue.emplace_back(neighbour, face->is_constrained(i) ? level + 1 : level);
      }
    }
  }
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f)
  {
    f->info() = f->info() % 2;
  }
}

/// A constrained Delaunay triangulation of the boundary polygon and the
/// landmarks at given positions. Cage vertex c is boundary vertex c for
/// c < boundary size, then the landmarks.
CDT triangulateCage(const Points2& cagePositions, int boundarySize)
{
  CDT cdt;
  std::vector<CDT::Vertex_handle> handles;
  for (Eigen::Index c = 0; c < cagePositions.rows(); ++c)
  {
    const auto before = cdt.number_of_vertices();
    auto handle = cdt.insert(toPoint(cagePositions.row(c)));
    if (cdt.number_of_vertices() == before)
    {
      throw Error("two cage vertices coincide (cage vertex " + std::to_string(c) + " and " +
        std::to_string(handle->info()) + ")");
    }
    handle->info() = static_cast<int>(c);
    handles.push_back(handle);
  }
  for (int b = 0; b < boundarySize; ++b)
  {
    cdt.insert_constraint(handles[b], handles[(b + 1) % boundarySize]);
  }
  markDomain(cdt);
  return cdt;
}

/// Where a part vertex sits in the cage: three cage vertices and weights.
struct CageCoordinates
{
  int corner[3];
  double weight[3];
};

bool barycentric(const Point& p, CDT::Face_handle face, CageCoordinates& at)
{
  const Point& a = face->vertex(0)->point();
  const Point& b = face->vertex(1)->point();
  const Point& c = face->vertex(2)->point();
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if (area <= 0.0)
  {
    return false;
  }
  const double wb = ((p.x() - a.x()) * (c.y() - a.y()) - (p.y() - a.y()) * (c.x() - a.x())) / area;
  const double wc = ((b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x())) / area;
  const double weights[3] = {1.0 - wb - wc, wb, wc};
  for (int k = 0; k < 3; ++k)
  {
    at.corner[k] = face->vertex(k)->info();
    at.weight[k] = weights[k];
  }
  return true;
}

/// The inside cage triangle nearest to p, for a part vertex that a fold left
/// by the boundary transfer put outside the boundary polygon (the transfer
/// has reported the fold): it then moves with the nearest triangle's affine
/// map, extrapolated, instead of failing the whole map.
CDT::Face_handle nearestInsideFace(const CDT& cdt, const Point& p)
{
  CDT::Face_handle nearest;
  double nearestDistance = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d q(p.x(), p.y(), 0.0);
  for (auto face = cdt.finite_faces_begin(); face != cdt.finite_faces_end(); ++face)
  {
    if (face->info() != 1)
    {
      continue;
    }
    const auto corner = [&](int k)
    { return Eigen::Vector3d(face->vertex(k)->point().x(), face->vertex(k)->point().y(), 0.0); };
    const double distance =
      (closestPointOnTriangle(q, corner(0), corner(1), corner(2)) - q).squaredNorm();
    if (distance < nearestDistance)
    {
      nearestDistance = distance;
      nearest = face;
    }
  }
  return nearest;
}

/// A landmark's target, drawn into the boundary polygon when it lies in the
/// sliver just outside: the two parts' boundaries share their vertices only
/// at the boundary landmarks, so where the partner's boundary has vertices
/// between this part's, it bulges out by up to a boundary triangle's height,
/// and a partner landmark next to the boundary can lie there. The target
/// then goes to the closest point of the polygon, nudged inside (the
/// residual tells by how much). A target farther out than a twentieth of the
/// polygon's size is an error.
Eigen::RowVector2d insideTarget(
  const CDT& polygon, const Points2& boundary, const Eigen::RowVector2d& target, int landmark)
{
  const auto face = polygon.locate(toPoint(target));
  if (!polygon.is_infinite(face) && face->info() == 1)
  {
    return target;
  }
  const auto nearest = nearestInsideFace(polygon, toPoint(target));
  const auto corner = [&](int k) {
    return Eigen::Vector3d(nearest->vertex(k)->point().x(), nearest->vertex(k)->point().y(), 0.0);
  };
  const Eigen::Vector3d outside(target.x(), target.y(), 0.0);
  const Eigen::Vector3d closest = closestPointOnTriangle(outside, corner(0), corner(1), corner(2));
  const double size = (boundary.colwise().maxCoeff() - boundary.colwise().minCoeff()).norm();
  if ((closest - outside).norm() > 0.05 * size)
  {
    std::ostringstream message;
    message << "the target of interior landmark " << landmark << " (" << target.x() << ", "
            << target.y() << ") lies outside the part's boundary, "
            << (closest - outside).norm() / size << " of the part's size away";
    throw Error(message.str());
  }
  const Eigen::Vector3d centre = (corner(0) + corner(1) + corner(2)) / 3.0;
  const Eigen::Vector3d inside = closest + 1e-6 * (centre - closest);
  return Eigen::RowVector2d(inside.x(), inside.y());
}

/// Cage coordinates of every free part vertex (-1 corners for cage vertices).
std::vector<CageCoordinates> locate(
  const CDT& cdt, const Points2& uv, const std::vector<int>& cageOf)
{
  std::vector<CageCoordinates> coordinates(uv.rows());
  CDT::Face_handle hint;
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    auto& at = coordinates[v];
    if (cageOf[v] >= 0)
    {
      at.corner[0] = -1;
      continue;
    }
    const Point p = toPoint(uv.row(v));
    CDT::Locate_type type;
    int index;
    auto face = cdt.locate(p, type, index, hint);
    if ((type == CDT::EDGE || type == CDT::VERTEX) && (cdt.is_infinite(face) || face->info() != 1))
    {
      // On the boundary: use an inside face through the same point.
      const auto around = type == CDT::EDGE ? face->neighbor(index) : face;
      face = around;
      if (type == CDT::VERTEX)
      {
        auto circulator = cdt.incident_faces(face->vertex(index));
        const auto end = circulator;
        do
        {
          if (!cdt.is_infinite(circulator) && circulator->info() == 1)
          {
            face = circulator;
            break;
          }
        } while (++circulator != end);
      }
    }
    if (cdt.is_infinite(face) || face->info() != 1 || !barycentric(p, face, at))
    {
      face = nearestInsideFace(cdt, p);
      if (face == CDT::Face_handle() || !barycentric(p, face, at))
      {
        throw Error("part vertex " + std::to_string(v) +
          " lies outside the part's own boundary polygon, which has no unfolded cage triangle");
      }
    }
    hint = face;
  }
  return coordinates;
}

/// A landmark's way to its target: a polyline inside the boundary polygon.
struct Path
{
  std::vector<Eigen::RowVector2d> points;
  std::vector<double> cumulative;

  /// The point at `fraction` of the length; the end itself, bitwise, at 1.
  Eigen::RowVector2d at(double fraction) const
  {
    if (fraction >= 1.0)
    {
      return points.back();
    }
    const double wanted = std::clamp(fraction, 0.0, 1.0) * cumulative.back();
    for (std::size_t i = 1; i < points.size(); ++i)
    {
      if (cumulative[i] >= wanted || i + 1 == points.size())
      {
        const double span = cumulative[i] - cumulative[i - 1];
        const double t = span > 0.0 ? (wanted - cumulative[i - 1]) / span : 1.0;
        return (1.0 - t) * points[i - 1] + t * points[i];
      }
    }
    return points.back();
  }
};

Path polyline(const std::vector<Eigen::RowVector2d>& points)
{
  Path path;
  path.points = points;
  path.cumulative.push_back(0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
  {
    path.cumulative.push_back(path.cumulative.back() + (points[i] - points[i - 1]).norm());
  }
  return path;
}

/// The triangles of the polygon's triangulation between two points: its dual
/// graph is a tree, so this sleeve is the only one.
std::vector<std::pair<CDT::Face_handle, int>> sleeve(
  const CDT& polygon, CDT::Face_handle start, CDT::Face_handle goal)
{
  std::map<CDT::Face_handle, std::pair<CDT::Face_handle, int>> cameFrom;
  std::deque<CDT::Face_handle> queue{start};
  cameFrom[start] = {CDT::Face_handle(), -1};
  while (!queue.empty() && !cameFrom.count(goal))
  {
    const auto face = queue.front();
    queue.pop_front();
    for (int i = 0; i < 3; ++i)
    {
      const auto neighbour = face->neighbor(i);
      if (!face->is_constrained(i) && !polygon.is_infinite(neighbour) && neighbour->info() == 1 &&
        !cameFrom.count(neighbour))
      {
        cameFrom[neighbour] = {face, i};
        queue.push_back(neighbour);
      }
    }
  }
  std::vector<std::pair<CDT::Face_handle, int>> exits;
  for (auto face = goal; face != start;)
  {
    const auto step = cameFrom.at(face);
    exits.push_back(step);
    face = step.first;
  }
  std::reverse(exits.begin(), exits.end());
  return exits;
}

double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  return cross(b - a, c - a);
}

Eigen::Vector2d position(const CDT::Vertex_handle& v)
{
  return Eigen::Vector2d(v->point().x(), v->point().y());
}

/// The shortest path through a sleeve (the funnel algorithm); returns its
/// corners, which are polygon vertices, with their cage indices.
std::vector<std::pair<Eigen::Vector2d, int>> funnel(const Eigen::Vector2d& from,
  const Eigen::Vector2d& to, const std::vector<std::pair<CDT::Face_handle, int>>& exits)
{
  // Portals with their left and right ends as seen when walking the sleeve.
  std::vector<std::pair<Eigen::Vector2d, int>> left{{from, -1}};
  std::vector<std::pair<Eigen::Vector2d, int>> right{{from, -1}};
  for (const auto& [face, edge] : exits)
  {
    left.emplace_back(position(face->vertex(CDT::cw(edge))), face->vertex(CDT::cw(edge))->info());
    right.emplace_back(
      position(face->vertex(CDT::ccw(edge))), face->vertex(CDT::ccw(edge))->info());
  }
  left.emplace_back(to, -1);
  right.emplace_back(to, -1);

  std::vector<std::pair<Eigen::Vector2d, int>> corners;
  Eigen::Vector2d apex = from;
  auto leftEnd = left[0];
  auto rightEnd = right[0];
  std::size_t leftIndex = 0, rightIndex = 0;
  for (std::size_t i = 1; i < left.size(); ++i)
  {
    // Narrow the funnel from the right, unless that crosses its left side:
    // then the left side's end is a corner and the funnel starts again there.
    if (turn(apex, rightEnd.first, right[i].first) >= 0.0)
    {
      if (apex == rightEnd.first || turn(apex, leftEnd.first, right[i].first) <= 0.0)
      {
        rightEnd = right[i];
        rightIndex = i;
      }
      else
      {
        corners.push_back(leftEnd);
        apex = leftEnd.first;
        rightEnd = leftEnd;
        i = rightIndex = leftIndex;
        continue;
      }
    }
    if (turn(apex, leftEnd.first, left[i].first) <= 0.0)
    {
      if (apex == leftEnd.first || turn(apex, rightEnd.first, left[i].first) >= 0.0)
      {
        leftEnd = left[i];
        leftIndex = i;
      }
      else
      {
        corners.push_back(rightEnd);
        apex = rightEnd.first;
        leftEnd = rightEnd;
        i = leftIndex = rightIndex;
        continue;
      }
    }
  }
  return corners;
}

bool crossesBoundary(const Points2& boundary, const Eigen::Vector2d& p, const Eigen::Vector2d& q);

/// A way from `from` to `to` inside the polygon: the shortest path, with each
/// corner at a reflex boundary vertex moved into the polygon along its
/// bisector, so that the landmark never grazes the boundary.
Path pathInside(const CDT& polygon, const Points2& boundary, const Eigen::RowVector2d& from,
  const Eigen::RowVector2d& to)
{
  const auto exits = sleeve(polygon, polygon.locate(toPoint(from)), polygon.locate(toPoint(to)));
  // Collinear boundary vertices can show up as corners of no turn: drop them.
  std::vector<std::pair<Eigen::Vector2d, int>> corners;
  Eigen::Vector2d last = from.transpose();
  const auto all = funnel(from.transpose(), to.transpose(), exits);
  for (std::size_t c = 0; c < all.size(); ++c)
  {
    const Eigen::Vector2d next =
      c + 1 < all.size() ? all[c + 1].first : Eigen::Vector2d(to.transpose());
    const double scale = (all[c].first - last).norm() * (next - all[c].first).norm();
    if (scale > 0.0 && std::abs(turn(last, all[c].first, next)) > 1e-9 * scale)
    {
      corners.push_back(all[c]);
      last = all[c].first;
    }
  }
  std::vector<Eigen::RowVector2d> points{from};
  const Eigen::Index size = boundary.rows();
  for (std::size_t c = 0; c < corners.size(); ++c)
  {
    const Eigen::Vector2d corner = corners[c].first;
    const Eigen::Vector2d next =
      c + 1 < corners.size() ? corners[c + 1].first : Eigen::Vector2d(to.transpose());
    const int b = corners[c].second;
    const Eigen::Vector2d before = boundary.row((b + size - 1) % size).transpose();
    const Eigen::Vector2d after = boundary.row((b + 1) % size).transpose();
    auto inwards = [](const Eigen::Vector2d& d)
    { return Eigen::Vector2d(-d.y(), d.x()).normalized(); };
    const Eigen::Vector2d bisector =
      (inwards(corner - before) + inwards(after - corner)).normalized();
    const Eigen::Vector2d previous = points.back().transpose();
    double clearance = 0.3 * std::min((corner - previous).norm(), (next - corner).norm());
    Eigen::Vector2d moved = corner;
    for (int attempt = 0; attempt < 20; ++attempt, clearance *= 0.5)
    {
      const Eigen::Vector2d candidate = corner + clearance * bisector;
      const bool last = c + 1 == corners.size();
      if (!crossesBoundary(boundary, previous, candidate) &&
        (!last || !crossesBoundary(boundary, candidate, next)))
      {
        moved = candidate;
        break;
      }
    }
    points.emplace_back(moved.transpose());
  }
  points.push_back(to);
  return polyline(points);
}

bool segmentsCross(const Point& a, const Point& b, const Point& c, const Point& d)
{
  const auto o1 = CGAL::orientation(a, b, c);
  const auto o2 = CGAL::orientation(a, b, d);
  const auto o3 = CGAL::orientation(c, d, a);
  const auto o4 = CGAL::orientation(c, d, b);
  return o1 != o2 && o3 != o4;
}

bool crossesBoundary(const Points2& boundary, const Eigen::Vector2d& p, const Eigen::Vector2d& q)
{
  const Eigen::Index size = boundary.rows();
  for (Eigen::Index i = 0; i < size; ++i)
  {
    if (segmentsCross(toPoint(p.transpose()), toPoint(q.transpose()), toPoint(boundary.row(i)),
          toPoint(boundary.row((i + 1) % size))))
    {
      return true;
    }
  }
  return false;
}

Path landmarkPath(const CDT& polygon, const Points2& boundary, const Eigen::RowVector2d& from,
  const Eigen::RowVector2d& to)
{
  if (crossesBoundary(boundary, from.transpose(), to.transpose()))
  {
    return pathInside(polygon, boundary, from, to);
  }
  return polyline({from, to});
}

bool cagePositive(const CDT& cdt, const Points2& cagePositions)
{
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (f->info() != 1)
    {
      continue;
    }
    const auto corner = [&](int k) -> Eigen::Vector2d
    { return cagePositions.row(f->vertex(k)->info()).transpose(); };
    if (!isCounterClockwise(corner(0), corner(1), corner(2)))
    {
      return false;
    }
  }
  return true;
}

double largestResidual(const Points2& uv, const Indices& landmarks, const Points2& targets)
{
  double residual = 0.0;
  for (Eigen::Index l = 0; l < landmarks.size(); ++l)
  {
    residual = std::max(residual, (uv.row(landmarks[l]) - targets.row(l)).norm());
  }
  return residual;
}

/// The part's positions when the cage vertices are at `cagePositions` and
/// the other vertices follow their cage coordinates.
Points2 follow(const Points2& uv, const std::vector<CageCoordinates>& coordinates,
  const Points2& cagePositions, const std::vector<int>& cageOf)
{
  Points2 moved = uv;
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    if (cageOf[v] >= 0)
    {
      moved.row(v) = cagePositions.row(cageOf[v]);
      continue;
    }
    const auto& at = coordinates[v];
    moved.row(v) = at.weight[0] * cagePositions.row(at.corner[0]) +
      at.weight[1] * cagePositions.row(at.corner[1]) +
      at.weight[2] * cagePositions.row(at.corner[2]);
  }
  return moved;
}

void requireDistinctTargets(const Points2& targets)
{
  std::map<std::pair<double, double>, Eigen::Index> seen;
  for (Eigen::Index l = 0; l < targets.rows(); ++l)
  {
    const auto [it, inserted] = seen.emplace(std::make_pair(targets(l, 0), targets(l, 1)), l);
    if (!inserted)
    {
      throw Error("interior landmarks " + std::to_string(it->second) + " and " + std::to_string(l) +
        " have the same target position");
    }
  }
}

/// The triangles that fold at `moved` and did not when the part came.
std::vector<int> newFolds(const PartRefinement& part, const Points2& moved)
{
  std::vector<int> folding;
  for (Eigen::Index f = 0; f < part.triangles.rows(); ++f)
  {
    if (!part.foldedBefore[f] && isFlipped(part.triangles, moved, static_cast<int>(f)))
    {
      folding.push_back(static_cast<int>(f));
    }
  }
  return folding;
}

/// The cage's edges inside the part, as pairs of cage vertices.
std::vector<std::array<int, 2>> interiorEdges(const CDT& cdt)
{
  std::vector<std::array<int, 2>> edges;
  for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
  {
    const auto [face, i] = *e;
    if (!face->is_constrained(i) && !cdt.is_infinite(face) && face->info() == 1)
    {
      edges.push_back({face->vertex(CDT::cw(i))->info(), face->vertex(CDT::ccw(i))->info()});
    }
  }
  return edges;
}

/// A step shortened below this, and still folding part triangles, splits
/// them instead: shorter steps rarely help a triangle that straddles a cage
/// edge, whose two sides turn apart.
constexpr double splitBelow = 1.0 / 64.0;

/// Splits the triangles that the step from `cagePositions` to `trial` would
/// fold (see splitAlongCage); the new points join the part with their cage
/// coordinates. Returns the part's positions after the step.
Points2 splitWhatFolds(PartRefinement& part, const CDT& cage, const Points2& cagePositions,
  const Points2& trial, std::vector<CageCoordinates>& coordinates, std::vector<int>& cageOf,
  Points2 moved)
{
  const auto folding = newFolds(part, moved);
  std::vector<EdgePoint> added;
  if (folding.empty() ||
    !splitAlongCage(part, {interiorEdges(cage), cagePositions, trial}, moved, folding, added))
  {
    return moved;
  }
  for (const EdgePoint& point : added)
  {
    coordinates.push_back(
      {{point.from, point.to, point.from}, {1.0 - point.ratio, point.ratio, 0.0}});
    cageOf.push_back(-1);
  }
  return follow(part.uv, coordinates, trial, cageOf);
}

/// The cage positions with the moving vertices (the last ones, one per path)
/// at parameter `at` of their paths.
Points2 positionsAt(const Points2& cagePositions, const std::vector<Path>& paths, double at)
{
  const int moving = static_cast<int>(paths.size());
  const int firstMoving = static_cast<int>(cagePositions.rows()) - moving;
  Points2 trial = cagePositions;
  for (int m = 0; m < moving; ++m)
  {
    trial.row(firstMoving + m) = paths[m].at(at);
  }
  return trial;
}

/// The size of the cage that the motion ended with; `pointCount` of its
/// vertices are part vertices, the rest Steiner points.
void recordCage(const CDT& cage, int pointCount, CageResult& result)
{
  result.cageVertices = static_cast<int>(cage.number_of_vertices());
  result.cageSteinerVertices = result.cageVertices - pointCount;
  result.cageTriangles = 0;
  for (auto f = cage.finite_faces_begin(); f != cage.finite_faces_end(); ++f)
  {
    result.cageTriangles += f->info() == 1 ? 1 : 0;
  }
}

/// Moves the cage vertices along their paths in steps that keep every cage
/// triangle and (while `strict`) every part triangle positive, the other
/// part vertices following their cage coordinates. Cage vertex c is the part
/// vertex with cageOf == c; the first boundarySize of them bound the part.
/// Returns the fraction of the motion done.
double runMotion(PartRefinement& part, std::vector<int> cageOf, int boundarySize,
  Points2 cagePositions, const std::vector<Path>& paths, const CageOptions& options,
  CageResult& result)
{
  double done = 0.0;
  double step = 1.0;
  bool strict = true;
  CDT cage = triangulateCage(cagePositions, boundarySize);
  auto coordinates = locate(cage, part.uv, cageOf);
  // Whether the cage is the Delaunay one of the current positions. The cage
  // keeps its connectivity while steps fit: each new cage edge cuts the part
  // anew, and pieces split along the old ones stay affine.
  bool fresh = true;
  while (done < 1.0 && result.steps < options.maxSteps)
  {
    const double next = std::min(1.0, done + step);
    Points2 trial = positionsAt(cagePositions, paths, next);
    const bool cageFits = cagePositive(cage, trial);
    Points2 moved = follow(part.uv, coordinates, trial, cageOf);
    if (cageFits && strict && fresh && step < splitBelow)
    {
      moved = splitWhatFolds(part, cage, cagePositions, trial, coordinates, cageOf, moved);
    }
    if (!cageFits || (strict && !newFolds(part, moved).empty()))
    {
      if (!fresh)
      {
        cage = triangulateCage(cagePositions, boundarySize);
        coordinates = locate(cage, part.uv, cageOf);
        fresh = true;
        continue;
      }
      ++result.shortenedSteps;
      step *= 0.5;
      if (step < 1e-9)
      {
        if (!strict)
        {
          break; // the cage itself cannot move on
        }
        // Blocked by the part's triangles: finish the motion guarding only
        // the cage, and let the count of folds tell.
        strict = false;
        step = 1.0 - done;
      }
      continue;
    }
    part.uv = std::move(moved);
    cagePositions = std::move(trial);
    done = next;
    step = std::min(2.0 * step, 1.0 - done);
    fresh = false;
    ++result.steps;
    if (options.progress)
    {
      options.progress(done);
    }
  }
  recordCage(cage, static_cast<int>(cagePositions.rows()), result);
  return done;
}

/// Where a blocked motion had to fold triangles, relax them locally with the
/// boundary and the landmarks held.
void repairWhatFolded(const Indices& boundary, const Indices& landmarks, CageResult& result)
{
  result.flipped = countFlipped(result.triangles, result.uv);
  if (result.flipped == 0)
  {
    return;
  }
  std::vector<bool> pinned(result.uv.rows(), false);
  for (const Indices* held : {&boundary, &landmarks})
  {
    for (Eigen::Index i = 0; i < held->size(); ++i)
    {
      pinned[(*held)[i]] = true;
    }
  }
  // Folds left by round-off are local; relaxing farther only costs time
  // (minutes on a 10k-point part, sweeping ring after ring).
  result.repairedVertices = repairFolds(result.triangles, result.uv, pinned, 16);
  result.flipped = countFlipped(result.triangles, result.uv);
}

/// The result's part: the refined one, its pieces and new points with their origins.
void storePart(const PartRefinement& part, CageResult& result)
{
  result.uv = part.uv;
  result.triangles = part.triangles;
  result.triangleOrigin =
    Eigen::Map<const Indices>(part.origin.data(), static_cast<Eigen::Index>(part.origin.size()));
  const auto added = static_cast<Eigen::Index>(part.pointOrigin.size());
  result.pointOrigin = Eigen::Map<const Indices>(part.pointOrigin.data(), added);
  result.pointWeights.resize(added, 3);
  for (Eigen::Index p = 0; p < added; ++p)
  {
    result.pointWeights.row(p) = part.pointWeights[p].transpose();
  }
  result.splitTriangles = part.splitCount();
}
} // namespace

CageResult deformByCage(const Triangles& F, const Points2& uv, const Indices& boundary,
  const Indices& landmarks, const Points2& targets, const CageOptions& options)
{
  CageResult result;
  PartRefinement part(F, uv);
  storePart(part, result);
  result.residualBefore = largestResidual(uv, landmarks, targets);
  const int boundarySize = static_cast<int>(boundary.size());
  const int landmarkCount = static_cast<int>(landmarks.size());
  if (landmarkCount == 0)
  {
    result.flipped = countFlipped(F, uv);
    result.converged = result.flipped == 0;
    return result;
  }
  requireDistinctTargets(targets);

  std::vector<int> cageOf(uv.rows(), -1);
  Points2 cagePositions(boundarySize + landmarkCount, 2);
  for (int b = 0; b < boundarySize; ++b)
  {
    cageOf[boundary[b]] = b;
    cagePositions.row(b) = uv.row(boundary[b]);
  }
  Points2 boundaryPositions = cagePositions.topRows(boundarySize);
  CDT polygon = triangulateCage(boundaryPositions, boundarySize);
  std::vector<Path> paths;
  for (int l = 0; l < landmarkCount; ++l)
  {
    cageOf[landmarks[l]] = boundarySize + l;
    cagePositions.row(boundarySize + l) = uv.row(landmarks[l]);
    paths.push_back(landmarkPath(polygon, boundaryPositions, uv.row(landmarks[l]),
      insideTarget(polygon, boundaryPositions, targets.row(l), l)));
  }

  const double done = runMotion(part, cageOf, boundarySize, cagePositions, paths, options, result);
  storePart(part, result);
  result.residualAfter = largestResidual(result.uv, landmarks, targets);
  repairWhatFolded(boundary, landmarks, result);
  result.converged = done >= 1.0 && result.flipped == 0;
  return result;
}

} // namespace densecorr
