// SPDX-License-Identifier: GPL-3.0-or-later
#include "RefinedMesh.h"

#include "densecorr/Geometry.h"

#include "densecorr/HalfedgeTopology.h"

#include <Eigen/Dense>

#include <algorithm>
#include <limits>
#include <map>

namespace densecorr
{

RefinedMesh::RefinedMesh(const TriangleMesh& input)
  : input_(input)
  , trianglesAtVertex_(input.vertexCount())
{
  const int vertices = input.vertexCount();
  const int triangles = input.triangleCount();
  points_.reserve(vertices);
  inputTriangle_.assign(vertices, -1);
  inputBarycentric_.assign(vertices, Eigen::Vector3d::Zero());
  for (int v = 0; v < vertices; ++v)
  {
    points_.emplace_back(input.points.row(v).transpose());
  }
  triangles_.reserve(triangles);
  parent_.reserve(triangles);
  for (int f = 0; f < triangles; ++f)
  {
    triangles_.emplace_back(input.triangles.row(f).transpose());
    parent_.push_back(f);
    for (int k = 0; k < 3; ++k)
    {
      const int v = input.triangles(f, k);
      trianglesAtVertex_[v].push_back(f);
      if (inputTriangle_[v] < 0)
      {
        inputTriangle_[v] = f;
        inputBarycentric_[v] = Eigen::Vector3d::Unit(k);
      }
    }
  }
}

TriangleMesh RefinedMesh::mesh() const
{
  TriangleMesh result;
  result.points.resize(vertexCount(), 3);
  for (int v = 0; v < vertexCount(); ++v)
  {
    result.points.row(v) = points_[v].transpose();
  }
  result.triangles.resize(triangleCount(), 3);
  for (int f = 0; f < triangleCount(); ++f)
  {
    result.triangles.row(f) = triangles_[f].transpose();
  }
  return result;
}

Eigen::Vector3d RefinedMesh::barycentricIn(int v, int inputTri) const
{
  const int own = inputTriangle_[v];
  if (own == inputTri || own < 0)
  {
    return inputBarycentric_[v];
  }
  // v lies on an edge or corner shared by both input triangles: move its
  // weights over by vertex id, which is exact.
  Eigen::Vector3d weights = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const double w = inputBarycentric_[v][k];
    if (w == 0.0)
    {
      continue;
    }
    const int corner = input_.triangles(own, k);
    int j = 0;
    while (j < 3 && input_.triangles(inputTri, j) != corner)
    {
      ++j;
    }
    if (j == 3)
    {
      throw Error("internal error: refined vertex " + std::to_string(v) +
        " does not lie on input triangle " + std::to_string(inputTri));
    }
    weights[j] += w;
  }
  return weights;
}

int RefinedMesh::addVertex(
  const Eigen::Vector3d& x, int inputTri, const Eigen::Vector3d& barycentric)
{
  points_.push_back(x);
  inputTriangle_.push_back(inputTri);
  inputBarycentric_.push_back(barycentric);
  trianglesAtVertex_.emplace_back();
  return vertexCount() - 1;
}

void RefinedMesh::setTriangle(int f, const Eigen::Vector3i& corners, int parent)
{
  if (f == triangleCount())
  {
    triangles_.push_back(corners);
    parent_.push_back(parent);
    children_[parent].push_back(f);
  }
  else
  {
    for (int k = 0; k < 3; ++k)
    {
      auto& around = trianglesAtVertex_[triangles_[f][k]];
      around.erase(std::remove(around.begin(), around.end(), f), around.end());
    }
    triangles_[f] = corners;
  }
  for (int k = 0; k < 3; ++k)
  {
    trianglesAtVertex_[corners[k]].push_back(f);
  }
}

Eigen::Vector3d RefinedMesh::locate(int f, const Eigen::Vector3d& inputWeights) const
{
  Eigen::Matrix3d corners;
  for (int k = 0; k < 3; ++k)
  {
    corners.col(k) = barycentricIn(triangles_[f][k], parent_[f]);
  }
  return corners.fullPivLu().solve(inputWeights);
}

int RefinedMesh::insert(const SurfacePoint& p, double snap)
{
  if (p.isVertex())
  {
    return p.vertex;
  }
  const int inputTri = p.triangle;
  const auto split = children_.find(inputTri);
  const std::vector<int> unsplit{inputTri};
  const std::vector<int>& candidates = split == children_.end() ? unsplit : split->second;
  // The child whose local weights are the least negative contains p.
  int best = -1;
  Eigen::Vector3d bestWeights;
  double bestMin = -std::numeric_limits<double>::infinity();
  for (const int f : candidates)
  {
    const Eigen::Vector3d weights = locate(f, p.barycentric);
    if (weights.minCoeff() > bestMin)
    {
      bestMin = weights.minCoeff();
      best = f;
      bestWeights = weights;
    }
  }
  bestWeights = bestWeights.cwiseMax(0.0);
  bestWeights /= bestWeights.sum();
  int largest;
  int smallest;
  bestWeights.maxCoeff(&largest);
  bestWeights.minCoeff(&smallest);
  const Eigen::Vector3i corners = triangles_[best];
  if (bestWeights[largest] > 1.0 - snap)
  {
    return corners[largest];
  }
  if (bestWeights[smallest] < snap)
  {
    const int a = corners[(smallest + 1) % 3];
    const int b = corners[(smallest + 2) % 3];
    const double wa = bestWeights[(smallest + 1) % 3];
    const double wb = bestWeights[(smallest + 2) % 3];
    return splitEdge(a, b, wb / (wa + wb));
  }
  return splitTriangle(best, bestWeights);
}

int RefinedMesh::splitTriangle(int f, const Eigen::Vector3d& weights)
{
  const Eigen::Vector3i c = triangles_[f];
  const int parent = parent_[f];
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d inputWeights = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    x += weights[k] * points_[c[k]];
    inputWeights += weights[k] * barycentricIn(c[k], parent);
  }
  const int n = addVertex(x, parent, inputWeights);
  if (children_.find(parent) == children_.end())
  {
    children_[parent] = {parent};
  }
  setTriangle(f, Eigen::Vector3i(c[0], c[1], n), parent);
  setTriangle(triangleCount(), Eigen::Vector3i(c[1], c[2], n), parent);
  setTriangle(triangleCount(), Eigen::Vector3i(c[2], c[0], n), parent);
  return n;
}

std::vector<int> RefinedMesh::trianglesWithEdge(int a, int b) const
{
  std::vector<int> shared;
  for (const int f : trianglesAtVertex_[a])
  {
    const auto& c = triangles_[f];
    if (c[0] == b || c[1] == b || c[2] == b)
    {
      shared.push_back(f);
    }
  }
  return shared;
}

int RefinedMesh::splitEdge(int a, int b, double t)
{
  const std::vector<int> faces = trianglesWithEdge(a, b);
  const int parent = parent_[faces.front()];
  const Eigen::Vector3d x = (1.0 - t) * points_[a] + t * points_[b];
  const Eigen::Vector3d weights =
    (1.0 - t) * barycentricIn(a, parent) + t * barycentricIn(b, parent);
  const int n = addVertex(x, parent, weights);
  for (const int f : faces)
  {
    const Eigen::Vector3i c = triangles_[f];
    // Rotate so that the split edge is c[0] -> c[1] in the triangle's own orientation.
    int k = 0;
    while (!((c[k] == a && c[(k + 1) % 3] == b) || (c[k] == b && c[(k + 1) % 3] == a)))
    {
      ++k;
    }
    const int from = c[k];
    const int to = c[(k + 1) % 3];
    const int apex = c[(k + 2) % 3];
    const int fParent = parent_[f];
    if (children_.find(fParent) == children_.end())
    {
      children_[fParent] = {fParent};
    }
    setTriangle(f, Eigen::Vector3i(from, n, apex), fParent);
    setTriangle(triangleCount(), Eigen::Vector3i(n, to, apex), fParent);
  }
  return n;
}

namespace
{
/// The triangle of `topology` that holds both path points, or -1 when they
/// lie on one edge (the segment between them is then part of that edge).
int commonTriangle(const PathPoint& p, const PathPoint& q, const HalfedgeTopology& topology)
{
  auto trianglesOfEdge = [&](int a, int b) {
    return std::array<int, 2>{topology.findHalfedge(a, b), topology.findHalfedge(b, a)};
  };
  auto contains = [&](int h, int v)
  {
    return h >= 0 &&
      (topology.tail(h) == v || topology.head(h) == v || topology.oppositeVertex(h) == v);
  };
  if (p.isVertex() && q.isVertex())
  {
    return -1;
  }
  if (p.isVertex() || q.isVertex())
  {
    const PathPoint& vertexPoint = p.isVertex() ? p : q;
    const PathPoint& edgePoint = p.isVertex() ? q : p;
    const int v = vertexPoint.vertex;
    if (v == edgePoint.edgeTail || v == edgePoint.edgeHead)
    {
      return -1;
    }
    for (const int h : trianglesOfEdge(edgePoint.edgeTail, edgePoint.edgeHead))
    {
      if (contains(h, v))
      {
        return HalfedgeTopology::face(h);
      }
    }
  }
  else
  {
    if (edgeKey(p.edgeTail, p.edgeHead) == edgeKey(q.edgeTail, q.edgeHead))
    {
      return -1;
    }
    for (const int h : trianglesOfEdge(p.edgeTail, p.edgeHead))
    {
      if (contains(h, q.edgeTail) && contains(h, q.edgeHead))
      {
        return HalfedgeTopology::face(h);
      }
    }
  }
  throw Error("internal error: consecutive geodesic points share no triangle");
}

using Polygon2 = std::vector<Eigen::Vector2d>;

/// Smallest angle of triangle (a, b, c), for choosing well-shaped ears.
double smallestAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  auto angle = [](const Eigen::Vector2d& o, const Eigen::Vector2d& u, const Eigen::Vector2d& w)
  { return std::atan2(std::abs(cross(u - o, w - o)), (u - o).dot(w - o)); };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

bool insideOrOn(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c, double eps)
{
  return cross(b - a, p - a) >= -eps && cross(c - b, p - b) >= -eps && cross(a - c, p - c) >= -eps;
}

/// Ear clipping of a simple counter-clockwise polygon (indices into xy),
/// taking the best-shaped valid ear each time; points on a polygon edge
/// never become the corner of a flat triangle.
void clipEars(
  std::vector<int> polygon, const Polygon2& xy, double eps, std::vector<Eigen::Vector3i>& triangles)
{
  while (polygon.size() > 3)
  {
    const int n = static_cast<int>(polygon.size());
    int bestEar = -1;
    double bestQuality = -1.0;
    int widestEar = 0;
    double widest = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i)
    {
      const auto& a = xy[polygon[(i + n - 1) % n]];
      const auto& b = xy[polygon[i]];
      const auto& c = xy[polygon[(i + 1) % n]];
      const double turn = cross(b - a, c - b);
      if (turn > widest)
      {
        widest = turn;
        widestEar = i;
      }
      if (turn <= eps)
      {
        continue;
      }
      bool empty = true;
      for (int j = 0; j < n && empty; ++j)
      {
        if (j != i && j != (i + 1) % n && j != (i + n - 1) % n)
        {
          empty = !insideOrOn(xy[polygon[j]], a, b, c, eps);
        }
      }
      const double quality = empty ? smallestAngle(a, b, c) : -1.0;
      if (quality > bestQuality)
      {
        bestQuality = quality;
        bestEar = i;
      }
    }
    const int ear = bestEar >= 0 ? bestEar : widestEar;
    triangles.emplace_back(polygon[(ear + n - 1) % n], polygon[ear], polygon[(ear + 1) % n]);
    polygon.erase(polygon.begin() + ear);
  }
  triangles.emplace_back(polygon[0], polygon[1], polygon[2]);
}

/// Splits the polygon along its chords (pairs of polygon positions that do
/// not cross) and triangulates each piece.
void triangulateWithChords(const std::vector<int>& polygon, std::vector<std::pair<int, int>> chords,
  const Polygon2& xy, double eps, std::vector<Eigen::Vector3i>& triangles)
{
  if (chords.empty())
  {
    clipEars(polygon, xy, eps, triangles);
    return;
  }
  const auto [first, second] = chords.back();
  chords.pop_back();
  auto position = [&](int id)
  { return static_cast<int>(std::find(polygon.begin(), polygon.end(), id) - polygon.begin()); };
  const int n = static_cast<int>(polygon.size());
  const int i = position(first);
  const int j = position(second);
  std::vector<int> one;
  std::vector<int> other;
  for (int k = i;; k = (k + 1) % n)
  {
    one.push_back(polygon[k]);
    if (k == j)
    {
      break;
    }
  }
  for (int k = j;; k = (k + 1) % n)
  {
    other.push_back(polygon[k]);
    if (k == i)
    {
      break;
    }
  }
  std::vector<std::pair<int, int>> chordsOfOne;
  std::vector<std::pair<int, int>> chordsOfOther;
  for (const auto& chord : chords)
  {
    const bool inOne = std::find(one.begin(), one.end(), chord.first) != one.end() &&
      std::find(one.begin(), one.end(), chord.second) != one.end();
    (inOne ? chordsOfOne : chordsOfOther).push_back(chord);
  }
  triangulateWithChords(one, chordsOfOne, xy, eps, triangles);
  triangulateWithChords(other, chordsOfOther, xy, eps, triangles);
}
} // namespace

int RefinedMesh::edgePointVertex(const PathPoint& p, const HalfedgeTopology& topology,
  std::unordered_map<std::uint64_t, std::vector<std::pair<double, int>>>& splits)
{
  int h = topology.findHalfedge(p.edgeTail, p.edgeHead);
  if (h < 0)
  {
    h = topology.findHalfedge(p.edgeHead, p.edgeTail);
  }
  const int parent = parent_[HalfedgeTopology::face(h)];
  const Eigen::Vector3d x = (1.0 - p.t) * points_[p.edgeTail] + p.t * points_[p.edgeHead];
  const Eigen::Vector3d weights =
    (1.0 - p.t) * barycentricIn(p.edgeTail, parent) + p.t * barycentricIn(p.edgeHead, parent);
  const int n = addVertex(x, parent, weights);
  // Splits are kept ordered from the lower vertex id of the edge.
  const double fromLower = p.edgeTail < p.edgeHead ? p.t : 1.0 - p.t;
  splits[edgeKey(p.edgeTail, p.edgeHead)].emplace_back(fromLower, n);
  return n;
}

void RefinedMesh::retriangulate(
  int f, const std::vector<int>& polygon, const std::vector<std::pair<int, int>>& chords)
{
  // An isometric frame of the (planar) triangle.
  const Eigen::Vector3i c = triangles_[f];
  const Eigen::Vector3d origin = points_[c[0]];
  const Eigen::Vector3d xAxis = (points_[c[1]] - origin).normalized();
  const Eigen::Vector3d normal = xAxis.cross(points_[c[2]] - origin);
  const Eigen::Vector3d yAxis = normal.cross(xAxis).normalized();
  Polygon2 xy(polygon.size());
  std::vector<int> positions(polygon.size());
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const Eigen::Vector3d d = points_[polygon[k]] - origin;
    xy[k] = Eigen::Vector2d(d.dot(xAxis), d.dot(yAxis));
    positions[k] = static_cast<int>(k);
  }
  const double scale =
    (points_[c[1]] - origin).squaredNorm() + (points_[c[2]] - origin).squaredNorm();
  std::vector<std::pair<int, int>> localChords;
  for (const auto& [u, w] : chords)
  {
    auto at = [&](int id)
    { return static_cast<int>(std::find(polygon.begin(), polygon.end(), id) - polygon.begin()); };
    localChords.emplace_back(at(u), at(w));
  }
  std::vector<Eigen::Vector3i> pieces;
  triangulateWithChords(positions, localChords, xy, 1e-12 * scale, pieces);
  const int parent = parent_[f];
  for (std::size_t k = 0; k < pieces.size(); ++k)
  {
    const Eigen::Vector3i corners(
      polygon[pieces[k][0]], polygon[pieces[k][1]], polygon[pieces[k][2]]);
    if (k == 0)
    {
      triangles_[f] = corners;
    }
    else
    {
      triangles_.push_back(corners);
      parent_.push_back(parent);
    }
  }
}

namespace
{
/// Per edge key, the points inserted on it: (parameter from the smaller
/// vertex, vertex id).
using EdgeSplits = std::unordered_map<std::uint64_t, std::vector<std::pair<double, int>>>;

/// The triangles that a chord crosses or whose edges gained points.
std::map<int, bool> affectedTriangles(
  const std::map<int, std::vector<std::pair<int, int>>>& chordsOfTriangle, const EdgeSplits& splits,
  const HalfedgeTopology& topology)
{
  std::map<int, bool> affected;
  for (const auto& entry : chordsOfTriangle)
  {
    affected[entry.first] = true;
  }
  for (const auto& entry : splits)
  {
    const int a = static_cast<int>(entry.first & 0xffffffffu);
    const int b = static_cast<int>(entry.first >> 32);
    for (const int h : {topology.findHalfedge(a, b), topology.findHalfedge(b, a)})
    {
      if (h >= 0)
      {
        affected[HalfedgeTopology::face(h)] = true;
      }
    }
  }
  return affected;
}

/// Triangle f's boundary with the points inserted on its edges, in order.
std::vector<int> splitPolygon(int f, const EdgeSplits& splits, const HalfedgeTopology& topology)
{
  std::vector<int> polygon;
  for (int k = 0; k < 3; ++k)
  {
    const int from = topology.triangles()(f, k);
    const int to = topology.triangles()(f, (k + 1) % 3);
    polygon.push_back(from);
    const auto split = splits.find(edgeKey(from, to));
    if (split == splits.end())
    {
      continue;
    }
    if (from < to)
    {
      for (const auto& s : split->second)
      {
        polygon.push_back(s.second);
      }
    }
    else
    {
      for (auto s = split->second.rbegin(); s != split->second.rend(); ++s)
      {
        polygon.push_back(s->second);
      }
    }
  }
  return polygon;
}
} // namespace

std::vector<std::vector<int>> RefinedMesh::insertPaths(
  const std::vector<std::vector<PathPoint>>& paths, const HalfedgeTopology& topology)
{
  EdgeSplits splits;
  std::map<int, std::vector<std::pair<int, int>>> chordsOfTriangle;
  std::vector<std::vector<int>> chains;
  for (const auto& path : paths)
  {
    std::vector<int> chain;
    for (const auto& p : path)
    {
      chain.push_back(p.isVertex() ? p.vertex : edgePointVertex(p, topology, splits));
    }
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
    {
      const int f = commonTriangle(path[k], path[k + 1], topology);
      if (f >= 0)
      {
        chordsOfTriangle[f].emplace_back(chain[k], chain[k + 1]);
      }
    }
    chains.push_back(std::move(chain));
  }
  for (auto& entry : splits)
  {
    std::sort(entry.second.begin(), entry.second.end());
  }
  for (const auto& entry : affectedTriangles(chordsOfTriangle, splits, topology))
  {
    const int f = entry.first;
    const std::vector<int> polygon = splitPolygon(f, splits, topology);
    const auto chords = chordsOfTriangle.find(f);
    retriangulate(f, polygon,
      chords == chordsOfTriangle.end() ? std::vector<std::pair<int, int>>{} : chords->second);
  }
  return chains;
}

} // namespace densecorr
