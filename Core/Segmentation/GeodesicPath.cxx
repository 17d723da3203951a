// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/GeodesicPath.h"

#include "densecorr/Geometry.h"

#include <boost/graph/astar_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace densecorr
{

namespace
{

using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, double>;
using GraphVertex = boost::graph_traits<Graph>::vertex_descriptor;

/// Thrown by the search visitors: Boost.Graph's way to stop a search early.
struct GoalReached
{
};

/// A search visitor (A* or Dijkstra, by its base) that stops at the goal.
template <typename Visitor>
class StopAtGoal : public Visitor
{
public:
  explicit StopAtGoal(GraphVertex goal)
    : goal_(goal)
  {
  }
  template <typename SearchGraph>
  void examine_vertex(GraphVertex u, const SearchGraph&) const
  {
    if (u == goal_)
    {
      throw GoalReached{};
    }
  }

private:
  GraphVertex goal_;
};
using StopAtGoalAStar = StopAtGoal<boost::default_astar_visitor>;
using StopAtGoalDijkstra = StopAtGoal<boost::default_dijkstra_visitor>;

/// Admissible and consistent for Euclidean edge lengths: no edge path is
/// shorter than the straight line.
class DistanceToGoal : public boost::astar_heuristic<Graph, double>
{
public:
  DistanceToGoal(const Points& points, int goal)
    : points_(&points)
    , goal_(points.row(goal).transpose())
  {
  }
  double operator()(GraphVertex u) const
  {
    return (points_->row(static_cast<Eigen::Index>(u)).transpose() - goal_).norm();
  }

private:
  const Points* points_;
  Eigen::Vector3d goal_;
};

/// Per-triangle flags of GeodesicPathFinder::findAvoiding; empty blocks none.
using Blocked = std::vector<bool>;

bool isOpen(const Blocked& blocked, int face)
{
  return blocked.empty() || !blocked[face];
}

bool allOpen(const std::vector<int>& faces, const Blocked& blocked)
{
  return std::all_of(faces.begin(), faces.end(), [&](int f) { return isOpen(blocked, f); });
}

Error disconnected(int from, int to, const Blocked& blocked)
{
  std::ostringstream message;
  message << "no path on the mesh from vertex " << from << " to vertex " << to
          << (blocked.empty() ? ": they lie in different connected components"
                              : " that avoids the blocked triangles");
  return Error(message.str());
}

/// Unsigned angle between two plane vectors, accurate near 0 and pi.
double angleBetween(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return std::atan2(std::abs(cross(a, b)), a.dot(b));
}

/// A flip is made only when it shortens the path by more than rounding: the
/// gain of a flip at angle pi - d is of order d^2 times the nearby segments.
constexpr double kFlipAngleTolerance = 1e-6;

/// A sequence of triangles, consecutive ones sharing an edge, from a triangle
/// with vertex `source` to one with vertex `target`. Only its sequence
/// matters: it fixes on which side of each vertex the path may go.
struct Strip
{
  int source = -1;
  int target = -1;
  std::vector<int> faces;
};

/// A strip unfolded into the plane, triangle after triangle. Each triangle's
/// new corner is a new planar point, so a mesh vertex the strip passes twice
/// has two points; a point is an end of a contiguous run of portals.
struct Development
{
  std::vector<Eigen::Vector2d> position;
  std::vector<int> vertex;
  /// Portal i is the edge between faces[i] and faces[i+1]: its half-edge in
  /// faces[i], and its (left, right) points seen walking along the strip.
  std::vector<int> portalHalfedge;
  std::vector<std::array<int, 2>> portal;
  std::vector<int> firstPortal;
  std::vector<int> lastPortal;
  int source = -1;
  int target = -1;

  int portalCount() const { return static_cast<int>(portal.size()); }
  /// First portal with point p, or portalCount() when none (the target).
  int runBegin(int p) const { return firstPortal[p] >= 0 ? firstPortal[p] : portalCount(); }
  /// Last portal with point p, or -1 when none (the source).
  int runEnd(int p) const { return lastPortal[p]; }
};

/// A vertex where the path bends and can be shortened by going round its
/// other side: faces[first..last] of the strip are replaced.
struct Flip
{
  int vertex = -1;
  int first = -1;
  int last = -1;
  /// The portals into and out of the run: faces[first] to faces[first+1],
  /// faces[last-1] to faces[last], as half-edges of the earlier face.
  int firstPortal = -1;
  int lastPortal = -1;
};

/// Faces passed walking round a vertex, and the half-edge of the face the
/// walk stopped at through which it arrived.
struct Walk
{
  std::vector<int> faces;
  int arrival = -1;
};

/// Vertex v as a path point, on the triangle of its first outgoing half-edge
/// (none for a vertex no triangle uses, which only a path from a vertex to
/// itself can be at).
PathPoint vertexPoint(const HalfedgeTopology& topology, int v)
{
  PathPoint p;
  p.vertex = v;
  const int h = topology.outgoing(v);
  if (h >= 0)
  {
    p.triangle = HalfedgeTopology::face(h);
    p.barycentric = Eigen::Vector3d::Unit(h % 3);
  }
  return p;
}

/// The point at t along half-edge h, on h's triangle: its tail is corner h % 3.
PathPoint edgePoint(const HalfedgeTopology& topology, int h, double t)
{
  PathPoint p;
  p.triangle = HalfedgeTopology::face(h);
  p.barycentric = Eigen::Vector3d::Zero();
  p.barycentric[h % 3] = 1.0 - t;
  p.barycentric[(h % 3 + 1) % 3] = t;
  p.edgeTail = topology.tail(h);
  p.edgeHead = topology.head(h);
  p.t = t;
  return p;
}
} // namespace

namespace
{
/// The labels of one A* search through the Steiner graph, kept from search
/// to search so that a search costs what it explores rather than the graph's
/// size: at a million vertices the graph has about ten million nodes, and
/// allocating and clearing fresh labels for each segment of a path was most
/// of the cut's time. Only the nodes a search reached are reset after it.
struct SteinerSearch
{
  std::vector<double> distance;
  std::vector<int> parent;
  std::vector<char> settled;
  std::vector<int> reached;

  explicit SteinerSearch(std::size_t nodes)
    : distance(nodes, std::numeric_limits<double>::infinity())
    , parent(nodes, -1)
    , settled(nodes, 0)
  {
  }
  void label(int node, double d, int from)
  {
    if (distance[node] == std::numeric_limits<double>::infinity())
    {
      reached.push_back(node);
    }
    distance[node] = d;
    parent[node] = from;
  }
  void reset()
  {
    for (const int node : reached)
    {
      distance[node] = std::numeric_limits<double>::infinity();
      parent[node] = -1;
      settled[node] = 0;
    }
    reached.clear();
  }
};
} // namespace

struct GeodesicPathFinder::Impl
{
  TriangleMesh mesh;
  HalfedgeTopology topology;
  GeodesicPathOptions options;
  /// The edge graph, both directions of every edge.
  Graph graph;
  /// Sum of the triangle angles at each vertex.
  std::vector<double> totalAngle;
  /// Angle of each triangle corner, indexed by half-edge (the corner at its tail).
  std::vector<double> cornerAngle;
  /// Undirected edges: the edge of each half-edge, and for each edge the
  /// half-edge its Steiner points are numbered along.
  std::vector<int> edgeOfHalfedge;
  std::vector<int> edgeHalfedge;
  /// Triangles at each vertex: vertexFaces[vertexFaceBegin[v] ...
  /// vertexFaceBegin[v+1]] (all of them, also at non-manifold vertices).
  std::vector<int> vertexFaceBegin;
  std::vector<int> vertexFaces;
  /// Labels of finished searches, for the next ones (find() is thread-safe:
  /// each running search holds its own).
  mutable std::mutex searchesMutex;
  mutable std::vector<std::unique_ptr<SteinerSearch>> idleSearches;

  Impl(const TriangleMesh& m, const HalfedgeTopology& t, const GeodesicPathOptions& o);
  void buildEdgeGraph();
  void buildIncidence();

  Eigen::Vector3d point(int v) const { return mesh.points.row(v).transpose(); }

  // The edge graph (EdgeDijkstra).
  bool joinedByOpenFace(int a, int b, const Blocked& blocked) const;
  template <typename SearchGraph>
  std::vector<int> vertexPath(const SearchGraph& g, int from, int to, const Blocked& blocked) const;
  std::vector<int> vertexPath(int from, int to, const Blocked& blocked) const;
  GeodesicPath edgePath(const std::vector<int>& vertices) const;

  // The Steiner graph that starts Smooth: node v < #V is vertex v, node
  // #V + k*e + j the j-th of the k points inside edge e.
  int vertexCount() const { return mesh.vertexCount(); }
  int nodeCount() const
  {
    return vertexCount() + options.steinerPoints * static_cast<int>(edgeHalfedge.size());
  }
  bool isVertexNode(int n) const { return n < vertexCount(); }
  int steinerNode(int h, int j) const;
  PathPoint nodePoint(int n) const;
  Eigen::Vector3d nodePosition(int n) const { return position(mesh, nodePoint(n)); }
  bool onFace(int n, int f) const;
  int commonFace(int a, int b, const Blocked& blocked) const;
  template <typename Visit>
  void forEachNeighbour(int n, const Blocked& blocked, Visit&& visit) const;
  std::vector<int> steinerPath(int from, int to, const Blocked& blocked) const;
  std::unique_ptr<SteinerSearch> takeSearch() const;
  void returnSearch(std::unique_ptr<SteinerSearch> search) const;

  // Strips.
  int otherEdgeAt(int h, int w) const;
  double cornerAt(int face, int w) const;
  std::optional<Walk> walkAround(int w, int leave, int target) const;
  std::optional<std::vector<int>> narrowerFan(
    int w, int from, int to, const Blocked& blocked) const;
  std::vector<Strip> strips(const std::vector<int>& nodes, const Blocked& blocked) const;
  int sharedHalfedge(int f, int g) const;

  // One straightening pass.
  Development develop(const Strip& strip) const;
  std::vector<int> funnel(const Development& d) const;
  std::vector<Flip> flips(const Development& d, const std::vector<int>& bends) const;
  std::optional<std::vector<int>> otherSide(
    const Strip& strip, const Flip& flip, const Blocked& blocked) const;
  bool applyFlips(Strip& strip, const std::vector<Flip>& flips, const Blocked& blocked) const;
  std::vector<PathPoint> trace(const Development& d, const std::vector<int>& bends) const;
  PathPoint crossing(
    const Development& d, int portal, const Eigen::Vector2d& from, const Eigen::Vector2d& to) const;
  GeodesicPath straighten(Strip strip, const Blocked& blocked) const;
  GeodesicPath smoothPath(int from, int to, const Blocked& blocked) const;
  GeodesicPath find(int from, int to, GeodesicMethod method, const Blocked& blocked) const;
  GeodesicPath finish(const std::vector<PathPoint>& points) const;
};

GeodesicPathFinder::Impl::Impl(
  const TriangleMesh& m, const HalfedgeTopology& t, const GeodesicPathOptions& o)
  : mesh(m)
  , topology(t)
  , options(o)
  , totalAngle(m.vertexCount(), 0.0)
  , cornerAngle(t.halfedgeCount(), 0.0)
  , edgeOfHalfedge(t.halfedgeCount(), -1)
{
  if (options.steinerPoints < 0 || options.maxIterations < 1 || !(options.snapTolerance >= 0.0) ||
    !(options.snapTolerance < 0.5))
  {
    std::ostringstream message;
    message << "geodesic path finder: options need steinerPoints >= 0 (not "
            << options.steinerPoints << "), maxIterations >= 1 (not " << options.maxIterations
            << ") and snapTolerance in [0, 0.5) (not " << options.snapTolerance << ")";
    throw Error(message.str());
  }
  for (int h = 0; h < topology.halfedgeCount(); ++h)
  {
    const Eigen::Vector3d along = point(topology.head(h)) - point(topology.tail(h));
    const Eigen::Vector3d back = point(topology.tail(topology.prev(h))) - point(topology.tail(h));
    cornerAngle[h] = std::atan2(along.cross(back).norm(), along.dot(back));
    totalAngle[topology.tail(h)] += cornerAngle[h];
    if (edgeOfHalfedge[h] < 0)
    {
      edgeOfHalfedge[h] = static_cast<int>(edgeHalfedge.size());
      edgeHalfedge.push_back(h);
      if (!topology.isBoundary(h))
      {
        edgeOfHalfedge[topology.opposite(h)] = edgeOfHalfedge[h];
      }
    }
  }
  buildEdgeGraph();
  buildIncidence();
}

void GeodesicPathFinder::Impl::buildEdgeGraph()
{
  std::vector<std::pair<GraphVertex, GraphVertex>> edges;
  std::vector<double> lengths;
  edges.reserve(2 * edgeHalfedge.size());
  lengths.reserve(2 * edgeHalfedge.size());
  for (const int h : edgeHalfedge)
  {
    const int a = topology.tail(h);
    const int b = topology.head(h);
    const double length = (point(b) - point(a)).norm();
    edges.emplace_back(a, b);
    edges.emplace_back(b, a);
    lengths.insert(lengths.end(), {length, length});
  }
  graph = Graph(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(), lengths.begin(),
    static_cast<std::size_t>(vertexCount()));
}

void GeodesicPathFinder::Impl::buildIncidence()
{
  vertexFaceBegin.assign(vertexCount() + 1, 0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++vertexFaceBegin[mesh.triangles(f, k) + 1];
    }
  }
  std::partial_sum(vertexFaceBegin.begin(), vertexFaceBegin.end(), vertexFaceBegin.begin());
  vertexFaces.resize(vertexFaceBegin.back());
  std::vector<int> fill(vertexFaceBegin.begin(), vertexFaceBegin.end() - 1);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      vertexFaces[fill[mesh.triangles(f, k)]++] = f;
    }
  }
}

// --- The edge graph ----------------------------------------------------------

/// Whether edge (a, b) borders an unblocked triangle.
bool GeodesicPathFinder::Impl::joinedByOpenFace(int a, int b, const Blocked& blocked) const
{
  for (int i = vertexFaceBegin[a]; i < vertexFaceBegin[a + 1]; ++i)
  {
    const int f = vertexFaces[i];
    if (isOpen(blocked, f) && onFace(b, f))
    {
      return true;
    }
  }
  return false;
}

std::vector<int> GeodesicPathFinder::Impl::vertexPath(
  int from, int to, const Blocked& blocked) const
{
  if (blocked.empty())
  {
    return vertexPath(graph, from, to, blocked);
  }
  // filtered_graph needs a default-constructible predicate: a std::function.
  const std::function<bool(boost::graph_traits<Graph>::edge_descriptor)> open =
    [this, &blocked](boost::graph_traits<Graph>::edge_descriptor e)
  {
    return joinedByOpenFace(static_cast<int>(boost::source(e, graph)),
      static_cast<int>(boost::target(e, graph)), blocked);
  };
  return vertexPath(boost::make_filtered_graph(graph, open), from, to, blocked);
}

template <typename SearchGraph>
std::vector<int> GeodesicPathFinder::Impl::vertexPath(
  const SearchGraph& g, int from, int to, const Blocked& blocked) const
{
  const auto n = static_cast<std::size_t>(vertexCount());
  std::vector<GraphVertex> predecessor(n);
  std::vector<double> distance(n);
  const auto index = boost::get(boost::vertex_index, graph);
  const auto predecessors = boost::make_iterator_property_map(predecessor.begin(), index);
  const auto distances = boost::make_iterator_property_map(distance.begin(), index);
  const auto weights = boost::get(boost::edge_bundle, graph);
  const auto source = static_cast<GraphVertex>(from);
  const auto goal = static_cast<GraphVertex>(to);
  try
  {
    if (options.search == GeodesicPathOptions::Search::AStar)
    {
      std::vector<double> rank(n);
      std::vector<boost::default_color_type> colour(n);
      boost::astar_search(g, source, DistanceToGoal(mesh.points, to),
        boost::predecessor_map(predecessors)
          .distance_map(distances)
          .weight_map(weights)
          .rank_map(boost::make_iterator_property_map(rank.begin(), index))
          .color_map(boost::make_iterator_property_map(colour.begin(), index))
          .visitor(StopAtGoalAStar(goal)));
    }
    else
    {
      boost::dijkstra_shortest_paths(g, source,
        boost::predecessor_map(predecessors)
          .distance_map(distances)
          .weight_map(weights)
          .visitor(StopAtGoalDijkstra(goal)));
    }
  }
  catch (const GoalReached&)
  {
    std::vector<int> path{to};
    for (GraphVertex v = goal; v != source; v = predecessor[v])
    {
      path.push_back(static_cast<int>(predecessor[v]));
    }
    std::reverse(path.begin(), path.end());
    return path;
  }
  throw disconnected(from, to, blocked);
}

GeodesicPath GeodesicPathFinder::Impl::edgePath(const std::vector<int>& vertices) const
{
  std::vector<PathPoint> points;
  points.reserve(vertices.size());
  for (const int v : vertices)
  {
    points.push_back(vertexPoint(topology, v));
  }
  return finish(points);
}

// --- The Steiner graph -------------------------------------------------------

/// The j-th Steiner point from tail(h) along half-edge h.
int GeodesicPathFinder::Impl::steinerNode(int h, int j) const
{
  const int k = options.steinerPoints;
  const int e = edgeOfHalfedge[h];
  return vertexCount() + k * e + (edgeHalfedge[e] == h ? j : k - 1 - j);
}

PathPoint GeodesicPathFinder::Impl::nodePoint(int n) const
{
  if (isVertexNode(n))
  {
    return vertexPoint(topology, n);
  }
  const int k = options.steinerPoints;
  const int h = edgeHalfedge[(n - vertexCount()) / k];
  const double t = static_cast<double>((n - vertexCount()) % k + 1) / (k + 1);
  return edgePoint(topology, h, t);
}

bool GeodesicPathFinder::Impl::onFace(int n, int f) const
{
  for (int c = 0; c < 3; ++c)
  {
    const bool on = isVertexNode(n) ? mesh.triangles(f, c) == n
                                    : edgeOfHalfedge[HalfedgeTopology::halfedge(f, c)] ==
        (n - vertexCount()) / options.steinerPoints;
    if (on)
    {
      return true;
    }
  }
  return false;
}

/// An unblocked triangle with both nodes on its boundary (consecutive nodes
/// of a Steiner path always have one).
int GeodesicPathFinder::Impl::commonFace(int a, int b, const Blocked& blocked) const
{
  const auto common = [&](int f) { return isOpen(blocked, f) && onFace(b, f); };
  if (isVertexNode(a))
  {
    const auto begin = vertexFaces.begin() + vertexFaceBegin[a];
    const auto end = vertexFaces.begin() + vertexFaceBegin[a + 1];
    const auto found = std::find_if(begin, end, common);
    return found == end ? -1 : *found;
  }
  const int h = edgeHalfedge[(a - vertexCount()) / options.steinerPoints];
  const int twin = topology.opposite(h);
  return common(HalfedgeTopology::face(h)) || twin < 0 ? HalfedgeTopology::face(h)
                                                       : HalfedgeTopology::face(twin);
}

/// Nodes joined to n by a segment inside one unblocked triangle: the
/// neighbours along its edges and every node on another side of its triangles.
template <typename Visit>
void GeodesicPathFinder::Impl::forEachNeighbour(int n, const Blocked& blocked, Visit&& visit) const
{
  const int k = options.steinerPoints;
  const auto visitInside = [&](int h)
  {
    for (int j = 0; j < k; ++j)
    {
      visit(steinerNode(h, j));
    }
  };
  if (isVertexNode(n))
  {
    for (int i = vertexFaceBegin[n]; i < vertexFaceBegin[n + 1]; ++i)
    {
      if (!isOpen(blocked, vertexFaces[i]))
      {
        continue;
      }
      int h = HalfedgeTopology::halfedge(vertexFaces[i], 0);
      while (topology.tail(h) != n)
      {
        h = HalfedgeTopology::next(h);
      }
      const int back = HalfedgeTopology::prev(h);
      visit(k == 0 ? topology.head(h) : steinerNode(h, 0));
      visit(k == 0 ? topology.tail(back) : steinerNode(back, k - 1));
      visitInside(HalfedgeTopology::next(h));
    }
    return;
  }
  const int e = (n - vertexCount()) / k;
  const int j = (n - vertexCount()) % k;
  const int h = edgeHalfedge[e];
  const int twin = topology.opposite(h);
  if (isOpen(blocked, HalfedgeTopology::face(h)) ||
    (twin >= 0 && isOpen(blocked, HalfedgeTopology::face(twin))))
  {
    visit(j == 0 ? topology.tail(h) : n - 1);
    visit(j == k - 1 ? topology.head(h) : n + 1);
  }
  for (const int g : {h, twin})
  {
    if (g >= 0 && isOpen(blocked, HalfedgeTopology::face(g)))
    {
      visit(topology.oppositeVertex(g));
      visitInside(HalfedgeTopology::next(g));
      visitInside(HalfedgeTopology::prev(g));
    }
  }
}

std::unique_ptr<SteinerSearch> GeodesicPathFinder::Impl::takeSearch() const
{
  {
    const std::lock_guard<std::mutex> lock(searchesMutex);
    if (!idleSearches.empty())
    {
      std::unique_ptr<SteinerSearch> search = std::move(idleSearches.back());
      idleSearches.pop_back();
      return search;
    }
  }
  return std::make_unique<SteinerSearch>(static_cast<std::size_t>(nodeCount()));
}

void GeodesicPathFinder::Impl::returnSearch(std::unique_ptr<SteinerSearch> search) const
{
  search->reset();
  const std::lock_guard<std::mutex> lock(searchesMutex);
  idleSearches.push_back(std::move(search));
}

/// A* from vertex `from` to vertex `to` through the Steiner graph, whose
/// segments cross triangles: its path is within a few percent of the exact
/// geodesic and, unlike an edge path, on the right side of nearly every
/// vertex, so that straightening ends in the right local minimum.
std::vector<int> GeodesicPathFinder::Impl::steinerPath(
  int from, int to, const Blocked& blocked) const
{
  // Handed back however the search ends, so that its labels are reset.
  const auto giveBack = [this](SteinerSearch* search)
  { returnSearch(std::unique_ptr<SteinerSearch>(search)); };
  const std::unique_ptr<SteinerSearch, decltype(giveBack)> search(takeSearch().release(), giveBack);
  const Eigen::Vector3d goal = point(to);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  search->label(from, 0.0, -1);
  open.emplace((goal - point(from)).norm(), from);
  while (!open.empty() && !search->settled[to])
  {
    const int u = open.top().second;
    open.pop();
    if (search->settled[u])
    {
      continue;
    }
    search->settled[u] = 1;
    const Eigen::Vector3d at = nodePosition(u);
    forEachNeighbour(u, blocked,
      [&](int v)
      {
        if (search->settled[v])
        {
          return;
        }
        const Eigen::Vector3d x = nodePosition(v);
        const double d = search->distance[u] + (x - at).norm();
        if (d < search->distance[v])
        {
          search->label(v, d, u);
          open.emplace(d + (goal - x).norm(), v);
        }
      });
  }
  if (!search->settled[to])
  {
    throw disconnected(from, to, blocked);
  }
  std::vector<int> path{to};
  while (path.back() != from)
  {
    path.push_back(search->parent[path.back()]);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// --- Strips ------------------------------------------------------------------

int GeodesicPathFinder::Impl::otherEdgeAt(int h, int w) const
{
  return topology.tail(h) == w ? HalfedgeTopology::prev(h) : HalfedgeTopology::next(h);
}

double GeodesicPathFinder::Impl::cornerAt(int face, int w) const
{
  for (int k = 0; k < 3; ++k)
  {
    const int h = HalfedgeTopology::halfedge(face, k);
    if (topology.tail(h) == w)
    {
      return cornerAngle[h];
    }
  }
  return 0.0;
}

/// Walks round w from the face of `leave` (an edge at w), out through
/// `leave`, until face `target`; none when the boundary or the start face
/// comes first.
std::optional<Walk> GeodesicPathFinder::Impl::walkAround(int w, int leave, int target) const
{
  const int start = HalfedgeTopology::face(leave);
  Walk walk;
  for (int h = topology.opposite(leave); h >= 0; h = topology.opposite(leave))
  {
    const int f = HalfedgeTopology::face(h);
    if (f == target)
    {
      walk.arrival = h;
      return walk;
    }
    if (f == start)
    {
      break;
    }
    walk.faces.push_back(f);
    leave = otherEdgeAt(h, w);
  }
  return std::nullopt;
}

/// The faces between faces `from` and `to` round their common vertex w, on
/// the side of smaller angle (Xin & Wang's initial strip); none when no walk
/// joins them (w is non-manifold).
std::optional<std::vector<int>> GeodesicPathFinder::Impl::narrowerFan(
  int w, int from, int to, const Blocked& blocked) const
{
  int h = HalfedgeTopology::halfedge(from, 0);
  while (topology.tail(h) != w)
  {
    h = HalfedgeTopology::next(h);
  }
  std::optional<std::vector<int>> best;
  double bestAngle = 0.0;
  for (const int leave : {h, HalfedgeTopology::prev(h)})
  {
    auto walk = walkAround(w, leave, to);
    if (!walk || !allOpen(walk->faces, blocked))
    {
      continue;
    }
    double angle = 0.0;
    for (const int f : walk->faces)
    {
      angle += cornerAt(f, w);
    }
    if (!best || angle < bestAngle)
    {
      best = std::move(walk->faces);
      bestAngle = angle;
    }
  }
  return best;
}

/// Strips along a Steiner path: the triangles its segments cross, joined
/// round the vertices it passes by their narrower unblocked fans. Where no
/// fan joins two triangles (a non-manifold vertex, or blocked triangles on
/// both sides) the path must pass that vertex: the strip ends there and the
/// next one starts.
std::vector<Strip> GeodesicPathFinder::Impl::strips(
  const std::vector<int>& nodes, const Blocked& blocked) const
{
  std::vector<Strip> result;
  Strip strip{nodes.front(), -1, {}};
  // A strip that steps back into the triangle it came from needs neither.
  const auto append = [&](int f)
  {
    std::vector<int>& faces = strip.faces;
    if (!faces.empty() && faces.back() == f)
    {
      return;
    }
    if (faces.size() >= 2 && faces[faces.size() - 2] == f)
    {
      faces.pop_back();
      return;
    }
    faces.push_back(f);
  };
  append(commonFace(nodes[0], nodes[1], blocked));
  for (std::size_t i = 1; i + 1 < nodes.size(); ++i)
  {
    const int next = commonFace(nodes[i], nodes[i + 1], blocked);
    if (isVertexNode(nodes[i]) && next != strip.faces.back())
    {
      const auto fan = narrowerFan(nodes[i], strip.faces.back(), next, blocked);
      if (fan)
      {
        std::for_each(fan->begin(), fan->end(), append);
      }
      else
      {
        strip.target = nodes[i];
        result.push_back(std::move(strip));
        strip = Strip{nodes[i], -1, {}};
      }
    }
    append(next);
  }
  strip.target = nodes.back();
  result.push_back(std::move(strip));
  return result;
}

int GeodesicPathFinder::Impl::sharedHalfedge(int f, int g) const
{
  for (int k = 0; k < 3; ++k)
  {
    const int h = HalfedgeTopology::halfedge(f, k);
    const int twin = topology.opposite(h);
    if (twin >= 0 && HalfedgeTopology::face(twin) == g)
    {
      return h;
    }
  }
  throw Error("geodesic strip: consecutive triangles " + std::to_string(f) + " and " +
    std::to_string(g) + " share no edge");
}

// --- One straightening pass --------------------------------------------------

namespace
{
/// Where corner c of a triangle goes when its edge (a, b) is already in the
/// plane at (pa, pb): to the left of pa->pb, as the triangle is counter-clockwise.
Eigen::Vector2d unfoldCorner(const Eigen::Vector2d& pa, const Eigen::Vector2d& pb,
  const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d edge = b - a;
  const Eigen::Vector3d toC = c - a;
  const double length = edge.norm();
  const Eigen::Vector2d along = (pb - pa).normalized();
  const Eigen::Vector2d left(-along.y(), along.x());
  return pa + (toC.dot(edge) / length) * along + (edge.cross(toC).norm() / length) * left;
}
} // namespace

Development GeodesicPathFinder::Impl::develop(const Strip& strip) const
{
  Development d;
  const auto addPoint = [&](int v, const Eigen::Vector2d& x)
  {
    d.position.push_back(x);
    d.vertex.push_back(v);
    d.firstPortal.push_back(-1);
    d.lastPortal.push_back(-1);
    return static_cast<int>(d.vertex.size()) - 1;
  };
  const int f0 = strip.faces.front();
  const auto corner = [&](int f, int k) { return mesh.triangles(f, k); };
  const Eigen::Vector2d p0(0.0, 0.0);
  const Eigen::Vector2d p1((point(corner(f0, 1)) - point(corner(f0, 0))).norm(), 0.0);
  std::array<int, 3> ids{addPoint(corner(f0, 0), p0), addPoint(corner(f0, 1), p1), -1};
  ids[2] = addPoint(corner(f0, 2),
    unfoldCorner(p0, p1, point(corner(f0, 0)), point(corner(f0, 1)), point(corner(f0, 2))));
  for (int k = 0; k < 3; ++k)
  {
    if (corner(f0, k) == strip.source)
    {
      d.source = ids[k];
    }
  }
  const int portals = static_cast<int>(strip.faces.size()) - 1;
  d.portalHalfedge.reserve(portals);
  d.portal.reserve(portals);
  for (int i = 0; i < portals; ++i)
  {
    const int h = sharedHalfedge(strip.faces[i], strip.faces[i + 1]);
    const int tailId = ids[h % 3];
    const int headId = ids[(h % 3 + 1) % 3];
    // Crossing h out of its own triangle, its head is on the left.
    d.portalHalfedge.push_back(h);
    d.portal.push_back({headId, tailId});
    for (const int p : {headId, tailId})
    {
      if (d.firstPortal[p] < 0)
      {
        d.firstPortal[p] = i;
      }
      d.lastPortal[p] = i;
    }
    const int g = topology.opposite(h);
    const int c = topology.oppositeVertex(g);
    const int cId = addPoint(c,
      unfoldCorner(d.position[headId], d.position[tailId], point(topology.head(h)),
        point(topology.tail(h)), point(c)));
    ids[g % 3] = headId;
    ids[(g % 3 + 1) % 3] = tailId;
    ids[(g % 3 + 2) % 3] = cId;
  }
  const int last = strip.faces.back();
  for (int k = 0; k < 3; ++k)
  {
    if (corner(last, k) == strip.target)
    {
      d.target = ids[k];
    }
  }
  return d;
}

/// The shortest path through the unfolded strip: the points where it bends,
/// source and target included ("simple stupid funnel", with points compared
/// by identity so that fans round a bend vertex need no special case).
std::vector<int> GeodesicPathFinder::Impl::funnel(const Development& d) const
{
  std::vector<int> bends{d.source};
  const int portals = d.portalCount();
  int apex = d.source;
  int left = apex;
  int right = apex;
  int leftPortal = -1;
  int rightPortal = -1;
  const auto side = [&](int tip, int p)
  {
    const Eigen::Vector2d& a = d.position[apex];
    return cross(d.position[tip] - a, d.position[p] - a);
  };
  const auto bendAt = [&](int tip, int tipPortal)
  {
    bends.push_back(tip);
    apex = tip;
    left = tip;
    right = tip;
    return tipPortal;
  };
  for (int i = 0; i <= portals; ++i)
  {
    const int pl = i < portals ? d.portal[i][0] : d.target;
    const int pr = i < portals ? d.portal[i][1] : d.target;
    // A tip at the apex leaves its side open; it narrows at the first point.
    if (pr != apex && pr != right && (right == apex || side(right, pr) >= 0.0))
    {
      if (left == apex || side(left, pr) < 0.0)
      {
        right = pr;
        rightPortal = i;
      }
      else
      {
        i = bendAt(left, leftPortal);
        continue;
      }
    }
    // Only the target, ending both sides, can be the right tip already.
    if (pl != apex && pl != left && pl != right && (left == apex || side(left, pl) <= 0.0))
    {
      if (right == apex || side(right, pl) > 0.0)
      {
        left = pl;
        leftPortal = i;
      }
      else
      {
        i = bendAt(right, rightPortal);
        continue;
      }
    }
  }
  if (bends.back() != d.target)
  {
    bends.push_back(d.target);
  }
  return bends;
}

/// Bends at interior vertices whose other side is flatter than a straight
/// line: going round that side is shorter (Xin & Wang's exchange).
std::vector<Flip> GeodesicPathFinder::Impl::flips(
  const Development& d, const std::vector<int>& bends) const
{
  std::vector<Flip> result;
  for (std::size_t k = 1; k + 1 < bends.size(); ++k)
  {
    const int p = bends[k];
    const int w = d.vertex[p];
    if (topology.isBoundaryVertex(w))
    {
      continue;
    }
    // The strip's side of the bend: from the incoming segment through the
    // portals at w to the outgoing one, all turning the same way.
    const Eigen::Vector2d& at = d.position[p];
    Eigen::Vector2d previous = d.position[bends[k - 1]] - at;
    double stripAngle = 0.0;
    for (int i = d.firstPortal[p]; i <= d.lastPortal[p]; ++i)
    {
      const int rim = d.portal[i][0] == p ? d.portal[i][1] : d.portal[i][0];
      const Eigen::Vector2d direction = d.position[rim] - at;
      stripAngle += angleBetween(previous, direction);
      previous = direction;
    }
    stripAngle += angleBetween(previous, d.position[bends[k + 1]] - at);
    const Flip flip{w, d.firstPortal[p], d.lastPortal[p] + 1, d.portalHalfedge[d.firstPortal[p]],
      d.portalHalfedge[d.lastPortal[p]]};
    if (totalAngle[w] - stripAngle < pi - kFlipAngleTolerance &&
      (result.empty() || result.back().last < flip.first))
    {
      result.push_back(flip);
    }
  }
  return result;
}

/// The triangles round flip.vertex on the other side, from the strip's
/// faces[first] to faces[last] (both excluded); none when the walk cannot
/// join them.
std::optional<std::vector<int>> GeodesicPathFinder::Impl::otherSide(
  const Strip& strip, const Flip& flip, const Blocked& blocked) const
{
  auto walk =
    walkAround(flip.vertex, otherEdgeAt(flip.firstPortal, flip.vertex), strip.faces[flip.last]);
  if (!walk || walk->arrival == topology.opposite(flip.lastPortal) ||
    !allOpen(walk->faces, blocked))
  {
    return std::nullopt;
  }
  return std::move(walk->faces);
}

/// Replaces each flip's run of faces by the other side; false when none could.
bool GeodesicPathFinder::Impl::applyFlips(
  Strip& strip, const std::vector<Flip>& flips, const Blocked& blocked) const
{
  std::vector<int> faces;
  faces.reserve(strip.faces.size());
  int next = 0;
  bool changed = false;
  for (const Flip& flip : flips)
  {
    const auto around = otherSide(strip, flip, blocked);
    if (!around)
    {
      continue;
    }
    faces.insert(faces.end(), strip.faces.begin() + next, strip.faces.begin() + flip.first + 1);
    faces.insert(faces.end(), around->begin(), around->end());
    next = flip.last;
    changed = true;
  }
  faces.insert(faces.end(), strip.faces.begin() + next, strip.faces.end());
  strip.faces = std::move(faces);
  return changed;
}

PathPoint GeodesicPathFinder::Impl::crossing(
  const Development& d, int portal, const Eigen::Vector2d& from, const Eigen::Vector2d& to) const
{
  const int h = d.portalHalfedge[portal];
  const Eigen::Vector2d& head = d.position[d.portal[portal][0]];
  const Eigen::Vector2d& tail = d.position[d.portal[portal][1]];
  const Eigen::Vector2d direction = to - from;
  const double t =
    std::clamp(-cross(direction, tail - from) / cross(direction, head - tail), 0.0, 1.0);
  return edgePoint(topology, h, t);
}

/// The path's points: its bends and where its straight runs cross portals.
std::vector<PathPoint> GeodesicPathFinder::Impl::trace(
  const Development& d, const std::vector<int>& bends) const
{
  std::vector<PathPoint> points{vertexPoint(topology, d.vertex[bends.front()])};
  for (std::size_t k = 0; k + 1 < bends.size(); ++k)
  {
    const Eigen::Vector2d& from = d.position[bends[k]];
    const Eigen::Vector2d& to = d.position[bends[k + 1]];
    for (int i = d.runEnd(bends[k]) + 1; i < d.runBegin(bends[k + 1]); ++i)
    {
      points.push_back(crossing(d, i, from, to));
    }
    points.push_back(vertexPoint(topology, d.vertex[bends[k + 1]]));
  }
  return points;
}

GeodesicPath GeodesicPathFinder::Impl::straighten(Strip strip, const Blocked& blocked) const
{
  Development d = develop(strip);
  std::vector<int> bends = funnel(d);
  int iterations = 1;
  while (iterations < options.maxIterations)
  {
    const std::vector<Flip> candidates = flips(d, bends);
    if (candidates.empty() || !applyFlips(strip, candidates, blocked))
    {
      break;
    }
    d = develop(strip);
    bends = funnel(d);
    ++iterations;
  }
  GeodesicPath path = finish(trace(d, bends));
  path.iterations = iterations;
  return path;
}

/// Snaps edge points near an end to it, drops repeated points (a path that
/// grazes a vertex can snap to it more than once: the loop between is cut)
/// and measures the length.
GeodesicPath GeodesicPathFinder::Impl::finish(const std::vector<PathPoint>& points) const
{
  GeodesicPath path;
  std::unordered_map<int, std::size_t> vertexAt;
  for (PathPoint p : points)
  {
    if (!p.isVertex() && (p.t <= options.snapTolerance || p.t >= 1.0 - options.snapTolerance))
    {
      p = vertexPoint(topology, p.t <= options.snapTolerance ? p.edgeTail : p.edgeHead);
    }
    if (p.isVertex())
    {
      const auto seen = vertexAt.find(p.vertex);
      if (seen != vertexAt.end())
      {
        for (std::size_t j = seen->second + 1; j < path.points.size(); ++j)
        {
          if (path.points[j].isVertex())
          {
            vertexAt.erase(path.points[j].vertex);
          }
        }
        path.points.resize(seen->second + 1);
        continue;
      }
      vertexAt.emplace(p.vertex, path.points.size());
    }
    path.points.push_back(p);
  }
  for (std::size_t j = 1; j < path.points.size(); ++j)
  {
    path.length += (position(mesh, path.points[j]) - position(mesh, path.points[j - 1])).norm();
  }
  return path;
}

GeodesicPath GeodesicPathFinder::Impl::smoothPath(int from, int to, const Blocked& blocked) const
{
  std::vector<PathPoint> start;
  const std::vector<int> nodes = steinerPath(from, to, blocked);
  std::transform(
    nodes.begin(), nodes.end(), std::back_inserter(start), [&](int n) { return nodePoint(n); });
  std::vector<PathPoint> points{vertexPoint(topology, from)};
  int iterations = 0;
  for (Strip& strip : strips(nodes, blocked))
  {
    const GeodesicPath piece = straighten(std::move(strip), blocked);
    points.insert(points.end(), piece.points.begin() + 1, piece.points.end());
    iterations += piece.iterations;
  }
  GeodesicPath path = finish(points);
  path.iterations = iterations;
  // Straightening shortens the Steiner path unless snapping lengthened an
  // already straight one or degenerate triangles unfolded badly.
  GeodesicPath steiner = finish(start);
  if (!(path.length <= steiner.length))
  {
    steiner.iterations = iterations;
    return steiner;
  }
  return path;
}

GeodesicPathFinder::GeodesicPathFinder(
  const TriangleMesh& mesh, const HalfedgeTopology& topology, const GeodesicPathOptions& options)
  : impl_(std::make_unique<const Impl>(mesh, topology, options))
{
}

GeodesicPathFinder::~GeodesicPathFinder() = default;
GeodesicPathFinder::GeodesicPathFinder(GeodesicPathFinder&&) noexcept = default;
GeodesicPathFinder& GeodesicPathFinder::operator=(GeodesicPathFinder&&) noexcept = default;

const GeodesicPathOptions& GeodesicPathFinder::options() const
{
  return impl_->options;
}

GeodesicPath GeodesicPathFinder::find(int from, int to, GeodesicMethod method) const
{
  return impl_->find(from, to, method, {});
}

GeodesicPath GeodesicPathFinder::findAvoiding(
  int from, int to, const std::vector<bool>& blockedTriangles, GeodesicMethod method) const
{
  if (static_cast<int>(blockedTriangles.size()) != impl_->mesh.triangleCount())
  {
    std::ostringstream message;
    message << "geodesic path from vertex " << from << " to vertex " << to << ": "
            << blockedTriangles.size() << " blocked-triangle flags for "
            << impl_->mesh.triangleCount() << " triangles";
    throw Error(message.str());
  }
  return impl_->find(from, to, method, blockedTriangles);
}

GeodesicPath GeodesicPathFinder::Impl::find(
  int from, int to, GeodesicMethod method, const Blocked& blocked) const
{
  const int n = mesh.vertexCount();
  if (from < 0 || from >= n || to < 0 || to >= n)
  {
    std::ostringstream message;
    message << "geodesic path from vertex " << from << " to vertex " << to << ": the mesh has " << n
            << " vertices";
    throw Error(message.str());
  }
  if (from == to)
  {
    GeodesicPath path;
    path.points.push_back(vertexPoint(topology, from));
    return path;
  }
  return method == GeodesicMethod::Smooth ? smoothPath(from, to, blocked)
                                          : edgePath(vertexPath(from, to, blocked));
}

} // namespace densecorr
