// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentRouting.h"

#include "RefinedMesh.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

namespace densecorr
{

namespace
{
/// Position of a path point along the boundary of triangle f: corner k is
/// k, a point on the edge from corner k to corner k+1 is k + its fraction.
double boundaryCoordinate(const PathPoint& p, int f, const HalfedgeTopology& topology)
{
  const auto& corners = topology.triangles();
  for (int k = 0; k < 3; ++k)
  {
    const int from = corners(f, k);
    const int to = corners(f, (k + 1) % 3);
    if (p.isVertex() && p.vertex == from)
    {
      return k;
    }
    if (!p.isVertex() && p.edgeTail == from && p.edgeHead == to)
    {
      return k + p.t;
    }
    if (!p.isVertex() && p.edgeTail == to && p.edgeHead == from)
    {
      return k + 1.0 - p.t;
    }
  }
  throw Error("internal error: a geodesic point is not on its triangle");
}

/// Whether chords (a0, a1) and (b0, b1) of a circle of circumference
/// `period` cross: their ends interleave round it (none shared).
bool chordsCross(double a0, double a1, double b0, double b1, double period = 3.0)
{
  if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
  {
    return false;
  }
  auto ahead = [period](double from, double x) { return std::fmod(x - from + period, period); };
  const double span = ahead(a0, a1);
  const bool firstInside = ahead(a0, b0) < span;
  const bool secondInside = ahead(a0, b1) < span;
  return firstInside != secondInside;
}

int sharedTriangle(const PathPoint& p, const PathPoint& q, const HalfedgeTopology& topology)
{
  auto touches = [&](int f, const PathPoint& x)
  {
    const auto& c = topology.triangles();
    auto isCorner = [&](int v) { return c(f, 0) == v || c(f, 1) == v || c(f, 2) == v; };
    return x.isVertex() ? isCorner(x.vertex) : isCorner(x.edgeTail) && isCorner(x.edgeHead);
  };
  const int v = p.isVertex() ? p.vertex : p.edgeTail;
  int found = -1;
  topology.forEachOutgoing(v,
    [&](int h)
    {
      const int f = HalfedgeTopology::face(h);
      if (found < 0 && touches(f, p) && touches(f, q))
      {
        found = f;
      }
    });
  return found;
}

/// The outgoing half-edges of v, counter-clockwise.
std::vector<int> fanOf(const HalfedgeTopology& topology, int v)
{
  std::vector<int> fan;
  topology.forEachOutgoing(v, [&](int h) { fan.push_back(h); });
  return fan;
}

/// How many positions a step from vertex v can take: 2i along fan[i],
/// 2i+1 into fan[i]'s triangle (between fan[i] and fan[i+1]), and for a
/// boundary vertex 2n along the last edge.
int fanPeriod(const HalfedgeTopology& topology, const std::vector<int>& fan, int v)
{
  return 2 * static_cast<int>(fan.size()) + (topology.isBoundaryVertex(v) ? 1 : 0);
}

/// The position (see fanPeriod) by which a path at vertex v goes to its
/// neighbouring point q; -1 when q is not next to v.
int fanPosition(
  const HalfedgeTopology& topology, const std::vector<int>& fan, int v, const PathPoint& q)
{
  const int along = q.isVertex() ? q.vertex
    : q.edgeTail == v            ? q.edgeHead
    : q.edgeHead == v            ? q.edgeTail
                                 : -1;
  const int n = static_cast<int>(fan.size());
  for (int i = 0; i < n; ++i)
  {
    const int head = topology.head(fan[i]);
    if (along >= 0 && head == along)
    {
      return 2 * i;
    }
    if (along < 0 &&
      edgeKey(head, topology.oppositeVertex(fan[i])) == edgeKey(q.edgeTail, q.edgeHead))
    {
      return 2 * i + 1;
    }
  }
  return along >= 0 && n > 0 && topology.oppositeVertex(fan.back()) == along ? 2 * n : -1;
}

/// Whether paths a and b, both through vertex v at their points ka and kb,
/// cross there rather than touch: their steps in and out of v interleave.
bool crossAtVertex(const HalfedgeTopology& topology, int v, const std::vector<PathPoint>& a,
  std::size_t ka, const std::vector<PathPoint>& b, std::size_t kb)
{
  const std::vector<int> fan = fanOf(topology, v);
  const int positions[] = {fanPosition(topology, fan, v, a[ka - 1]),
    fanPosition(topology, fan, v, a[ka + 1]), fanPosition(topology, fan, v, b[kb - 1]),
    fanPosition(topology, fan, v, b[kb + 1])};
  return std::none_of(std::begin(positions), std::end(positions), [](int p) { return p < 0; }) &&
    chordsCross(
      positions[0], positions[1], positions[2], positions[3], fanPeriod(topology, fan, v));
}

/// Segment and point index of the first segment through each vertex.
using FirstAtVertex = std::unordered_map<int, std::pair<int, std::size_t>>;

std::unordered_map<int, int> landmarkAtVertex(const TraceContext& context)
{
  std::unordered_map<int, int> landmarkAt;
  for (int l = 0; l < static_cast<int>(context.vertexOfLandmark.size()); ++l)
  {
    landmarkAt[context.vertexOfLandmark[l]] = l;
  }
  return landmarkAt;
}

/// The meetings at the inner vertices of segment s: a landmark it passes
/// through, or a segment through the same vertex before it.
void meetingsAtVertices(const std::vector<const GeodesicPath*>& geodesics, int s,
  const TraceContext& context, const std::unordered_map<int, int>& landmarkAt,
  FirstAtVertex& segmentAtVertex, std::vector<Meeting>& meetings)
{
  const auto& points = geodesics[s]->points;
  for (std::size_t k = 1; k + 1 < points.size(); ++k)
  {
    if (!points[k].isVertex())
    {
      continue;
    }
    const int v = points[k].vertex;
    const Eigen::Vector3d where = context.mesh.points.row(v).transpose();
    const auto landmark = landmarkAt.find(v);
    if (landmark != landmarkAt.end())
    {
      meetings.push_back({s, -1, landmark->second, where});
      continue;
    }
    const auto [it, inserted] = segmentAtVertex.emplace(v, std::make_pair(s, k));
    if (!inserted)
    {
      const auto [other, at] = it->second;
      meetings.push_back({s, other, -1, where,
        crossAtVertex(context.topology, v, points, k, geodesics[other]->points, at)});
    }
  }
}

/// A segment's pass through a triangle, between two points of its boundary
/// (see boundaryCoordinate).
struct Chord
{
  int segment;
  double from, to;
};

/// Where the segments run: the last segment along each edge, and the chords
/// each triangle is crossed by.
struct Traversal
{
  std::unordered_map<std::uint64_t, int> segmentAlongEdge;
  std::unordered_map<int, std::vector<Chord>> chordsOfTriangle;
};

bool runsAlongAnEdge(const PathPoint& p, const PathPoint& q)
{
  if (p.isVertex())
  {
    return p.vertex == q.edgeTail || p.vertex == q.edgeHead;
  }
  if (q.isVertex())
  {
    return q.vertex == p.edgeTail || q.vertex == p.edgeHead;
  }
  return edgeKey(p.edgeTail, p.edgeHead) == edgeKey(q.edgeTail, q.edgeHead);
}

/// Adds the steps of segment s to the traversal.
void traverse(const std::vector<PathPoint>& points, int s, const HalfedgeTopology& topology,
  Traversal& traversal)
{
  for (std::size_t k = 0; k + 1 < points.size(); ++k)
  {
    const PathPoint& p = points[k];
    const PathPoint& q = points[k + 1];
    if (p.isVertex() && q.isVertex())
    {
      traversal.segmentAlongEdge[edgeKey(p.vertex, q.vertex)] = s;
      continue;
    }
    if (runsAlongAnEdge(p, q))
    {
      continue;
    }
    const int f = sharedTriangle(p, q, topology);
    if (f < 0)
    {
      throw Error("internal error: consecutive geodesic points share no triangle");
    }
    traversal.chordsOfTriangle[f].push_back(
      {s, boundaryCoordinate(p, f, topology), boundaryCoordinate(q, f, topology)});
  }
}

/// The meetings of segment s's edge points with a segment along that edge.
void meetingsOnEdges(const std::vector<PathPoint>& points, int s, const TriangleMesh& mesh,
  const Traversal& traversal, std::vector<Meeting>& meetings)
{
  const auto& alongEdge = traversal.segmentAlongEdge;
  for (const auto& p : points)
  {
    const auto along =
      p.isVertex() ? alongEdge.end() : alongEdge.find(edgeKey(p.edgeTail, p.edgeHead));
    if (along != alongEdge.end())
    {
      meetings.push_back({s, along->second, -1, position(mesh, p)});
    }
  }
}

/// The crossings of chords inside one triangle, placed at its centre.
void meetingsInTriangles(
  const Traversal& traversal, const TriangleMesh& mesh, std::vector<Meeting>& meetings)
{
  for (const auto& [f, chords] : traversal.chordsOfTriangle)
  {
    for (std::size_t i = 0; i < chords.size(); ++i)
    {
      for (std::size_t j = i + 1; j < chords.size(); ++j)
      {
        if (chordsCross(chords[i].from, chords[i].to, chords[j].from, chords[j].to))
        {
          Eigen::Vector3d centre = Eigen::Vector3d::Zero();
          for (int k = 0; k < 3; ++k)
          {
            centre += mesh.points.row(mesh.triangles(f, k)).transpose() / 3.0;
          }
          meetings.push_back({chords[i].segment, chords[j].segment, -1, centre, true});
        }
      }
    }
  }
}

/// What separateSegments() (SegmentRouting.h) works with during one call.
class SegmentRouter
{
public:
  SegmentRouter(const TraceContext& context, const std::vector<CutSegment>& segments,
    const GeodesicPathFinder& finder, GeodesicMethod method)
    : context_(context)
    , segments_(segments)
    , finder_(finder)
    , method_(method)
  {
  }

  /// Replaces the geodesics that meet others (the `meetings` among them)
  /// by routes that do not, where such routes exist; returns the segments
  /// replaced.
  std::vector<int> separate(
    std::vector<GeodesicPath>& geodesics, const std::vector<Meeting>& meetings) const
  {
    const int n = static_cast<int>(geodesics.size());
    Placed placed = pointersTo(geodesics);
    if (std::any_of(
          meetings.begin(), meetings.end(), [&](const Meeting& m) { return crossesForReal(m); }))
    {
      return {};
    }
    const auto groups = meetingGroups(meetings, n);
    // Segments that meet none are placed first: they stay true geodesics.
    for (const auto& group : groups)
    {
      for (const int s : group)
      {
        placed[s] = nullptr;
      }
    }
    const std::vector<GeodesicPath> free = geodesics;
    std::vector<int> rerouted;
    for (const auto& group : groups)
    {
      std::optional<Trial> best;
      for (const auto& order : ordersOf(group, free))
      {
        Trial trial = place(order, free, placed);
        if (!best || trial.betterThan(*best))
        {
          best = std::move(trial);
        }
      }
      for (std::size_t i = 0; i < best->order.size(); ++i)
      {
        const int s = best->order[i];
        geodesics[s] = std::move(best->routes[i]);
        placed[s] = &geodesics[s];
        if (best->rerouted[i])
        {
          rerouted.push_back(s);
        }
      }
    }
    std::sort(rerouted.begin(), rerouted.end());
    return rerouted;
  }

  /// Open segment s traced after the `geodesics` before it: the shortest
  /// route that keeps off them (see routeAround). It may leave its start
  /// into any sector between the placed segments there, since only the
  /// side that holds its tip is open all the way, so it stays in the part
  /// it opens; none when no route keeps off them.
  std::optional<GeodesicPath> traceOpen(int s, const std::vector<GeodesicPath>& geodesics) const
  {
    Placed placed(segments_.size(), nullptr);
    for (std::size_t t = 0; t < geodesics.size(); ++t)
    {
      placed[t] = &geodesics[t];
    }
    return routeAround(s, nullptr, placed);
  }

private:
  using Placed = std::vector<const GeodesicPath*>;

  /// One group's segments placed in one order.
  struct Trial
  {
    std::vector<int> order;
    std::vector<GeodesicPath> routes;
    std::vector<bool> rerouted;
    /// Segments left on their geodesics although these meet placed ones.
    int failures = 0;
    double length = 0.0;

    bool betterThan(const Trial& other) const
    {
      return std::make_pair(failures, length) < std::make_pair(other.failures, other.length);
    }
  };

  /// Whether the meeting is a crossing of segments with no common landmark
  /// (or of one segment with itself): the paths as given cross, and a detour
  /// round the end of one would move that landmark to the other side of the
  /// other, a different cut from the one asked for, so it is reported
  /// instead. Segments from a common landmark, such as the two at a
  /// fingertip, come apart by turning round it.
  bool crossesForReal(const Meeting& m) const
  {
    if (!m.crossing || m.other == m.segment)
    {
      return m.crossing;
    }
    const CutSegment& a = segments_[m.segment];
    const CutSegment& b = segments_[m.other];
    return a.from != b.from && a.from != b.to && a.to != b.from && a.to != b.to;
  }

  /// The segments that meet, grouped by meeting each other directly or
  /// through others, in order of their first segment.
  static std::vector<std::vector<int>> meetingGroups(const std::vector<Meeting>& meetings, int n)
  {
    std::vector<int> root(n);
    std::iota(root.begin(), root.end(), 0);
    const std::function<int(int)> rootOf = [&](int s)
    { return root[s] == s ? s : root[s] = rootOf(root[s]); };
    std::vector<bool> meets(n, false);
    for (const Meeting& m : meetings)
    {
      meets[m.segment] = true;
      if (m.other >= 0)
      {
        meets[m.other] = true;
        root[rootOf(m.segment)] = rootOf(m.other);
      }
    }
    std::map<int, std::vector<int>> byRoot;
    std::vector<std::vector<int>> groups;
    for (int s = 0; s < n; ++s)
    {
      if (meets[s])
      {
        byRoot[rootOf(s)].push_back(s);
      }
    }
    for (auto& entry : byRoot)
    {
      groups.push_back(std::move(entry.second));
    }
    std::sort(groups.begin(), groups.end());
    return groups;
  }

  /// Small groups (a fingertip's pair) try every order, so that the detour
  /// falls on whichever segment it lengthens least; larger ones go shortest
  /// first.
  static std::vector<std::vector<int>> ordersOf(
    std::vector<int> group, const std::vector<GeodesicPath>& free)
  {
    constexpr std::size_t kLargestPermuted = 3;
    if (group.size() > kLargestPermuted)
    {
      std::sort(
        group.begin(), group.end(), [&](int a, int b) { return free[a].length < free[b].length; });
      return {group};
    }
    std::vector<std::vector<int>> orders;
    do
    {
      orders.push_back(group);
    } while (std::next_permutation(group.begin(), group.end()));
    return orders;
  }

  /// Places the segments in `order` after the `placed` ones: each on its
  /// geodesic where that meets none placed before it, else round them.
  Trial place(
    const std::vector<int>& order, const std::vector<GeodesicPath>& free, Placed placed) const
  {
    Trial trial;
    trial.order = order;
    trial.routes.reserve(order.size());
    for (const int s : order)
    {
      const bool meets = meetsPlaced(s, free[s], placed);
      std::optional<GeodesicPath> route =
        meets ? routeAround(s, &free[s], placed) : std::optional<GeodesicPath>{};
      trial.rerouted.push_back(route.has_value());
      trial.failures += meets && !route ? 1 : 0;
      trial.routes.push_back(route ? std::move(*route) : free[s]);
      trial.length += trial.routes.back().length;
      placed[s] = &trial.routes.back();
    }
    return trial;
  }

  bool meetsPlaced(int s, const GeodesicPath& path, Placed placed) const
  {
    placed[s] = &path;
    const auto meetings = meetingsOf(placed, context_);
    return std::any_of(meetings.begin(), meetings.end(),
      [&](const Meeting& m) { return m.segment == s || m.other == s; });
  }

  /// The shortest route that keeps a triangle's gap from the placed
  /// segments, or else one that only does not touch them.
  std::optional<GeodesicPath> routeAround(
    int s, const GeodesicPath* free, const Placed& placed) const
  {
    for (const bool keepGap : {true, false})
    {
      try
      {
        GeodesicPath path = finder_.findAvoiding(vertexOf(segments_[s].from),
          vertexOf(segments_[s].to), blockedFor(s, free, placed, keepGap), method_);
        if (!meetsPlaced(s, path, placed))
        {
          return path;
        }
      }
      catch (const Error&)
      {
        // No route: try a narrower gap, or keep the geodesic for the report.
      }
    }
    return std::nullopt;
  }

  int vertexOf(int landmark) const { return context_.vertexOfLandmark[landmark]; }

  /// Triangles segment s must not enter: those at placed segments' vertices
  /// and at other landmarks, and those whose edges placed segments cross;
  /// with keepGap also their neighbours, except round s's own landmarks,
  /// where segments meet; and round those landmarks, the sectors between
  /// placed segments that s's geodesic `free` does not leave by (none
  /// without it).
  std::vector<bool> blockedFor(
    int s, const GeodesicPath* free, const Placed& placed, bool keepGap) const
  {
    const auto& mesh = context_.mesh;
    const auto& topology = context_.topology;
    const int from = vertexOf(segments_[s].from);
    const int to = vertexOf(segments_[s].to);
    std::vector<bool> blockedVertex(mesh.vertexCount(), false);
    std::vector<bool> blocked(mesh.triangleCount(), false);
    for (const int v : context_.vertexOfLandmark)
    {
      blockedVertex[v] = true;
    }
    for (const GeodesicPath* path : placed)
    {
      if (!path)
      {
        continue;
      }
      for (const PathPoint& p : path->points)
      {
        if (p.isVertex())
        {
          blockedVertex[p.vertex] = true;
          continue;
        }
        int h = topology.findHalfedge(p.edgeTail, p.edgeHead);
        h = h >= 0 ? h : topology.findHalfedge(p.edgeHead, p.edgeTail);
        for (const int g : {h, topology.opposite(h)})
        {
          if (g >= 0)
          {
            blocked[HalfedgeTopology::face(g)] = true;
          }
        }
      }
    }
    blockedVertex[from] = false;
    blockedVertex[to] = false;
    const auto hasCorner = [&](int f, const std::vector<bool>& marked)
    {
      return marked[mesh.triangles(f, 0)] || marked[mesh.triangles(f, 1)] ||
        marked[mesh.triangles(f, 2)];
    };
    for (int f = 0; f < mesh.triangleCount(); ++f)
    {
      blocked[f] = blocked[f] || hasCorner(f, blockedVertex);
    }
    if (keepGap)
    {
      widen(blocked, from, to);
    }
    if (free)
    {
      blockOtherSectors(s, segments_[s].from, *free, placed, blocked);
      blockOtherSectors(s, segments_[s].to, *free, placed, blocked);
    }
    return blocked;
  }

  /// Blocks every triangle with a corner on a blocked one, but those at
  /// vertices `from` and `to`.
  void widen(std::vector<bool>& blocked, int from, int to) const
  {
    const auto& mesh = context_.mesh;
    std::vector<bool> near(mesh.vertexCount(), false);
    for (int f = 0; f < mesh.triangleCount(); ++f)
    {
      if (blocked[f])
      {
        for (int k = 0; k < 3; ++k)
        {
          near[mesh.triangles(f, k)] = true;
        }
      }
    }
    for (int f = 0; f < mesh.triangleCount(); ++f)
    {
      bool touchesEnd = false;
      bool touchesNear = false;
      for (int k = 0; k < 3; ++k)
      {
        const int v = mesh.triangles(f, k);
        touchesEnd = touchesEnd || v == from || v == to;
        touchesNear = touchesNear || near[v];
      }
      blocked[f] = blocked[f] || (touchesNear && !touchesEnd);
    }
  }

  /// Placed segments that end at a landmark divide its fan into sectors.
  /// Segment s may leave the landmark only into the sector its geodesic
  /// leaves by (into either sector beside a placed segment whose first
  /// step it shares), so that a
  /// detour never takes it round to the other side of a cut through the
  /// landmark and the cyclic order of paths there stays that of the
  /// geodesics.
  void blockOtherSectors(int s, int landmark, const GeodesicPath& free, const Placed& placed,
    std::vector<bool>& blocked) const
  {
    const auto& topology = context_.topology;
    const int v = vertexOf(landmark);
    const std::vector<int> fan = fanOf(topology, v);
    // The step by which a path leaves (or enters) v, one of its ends.
    const auto leaving = [&](const GeodesicPath& path)
    {
      const auto& points = path.points;
      return fanPosition(
        topology, fan, v, points.front().vertex == v ? points[1] : points[points.size() - 2]);
    };
    std::set<int> taken;
    for (int t = 0; t < static_cast<int>(placed.size()); ++t)
    {
      const bool endsHere = segments_[t].from == landmark || segments_[t].to == landmark;
      if (t != s && placed[t] && endsHere)
      {
        taken.insert(leaving(*placed[t]));
      }
    }
    taken.erase(-1);
    const int leaves = leaving(free);
    if (taken.size() < 2 || leaves < 0)
    {
      return;
    }
    const auto below = taken.lower_bound(leaves);
    const auto above = taken.upper_bound(leaves);
    const int first = below == taken.begin() ? *taken.rbegin() : *std::prev(below);
    const int last = above == taken.end() ? *taken.begin() : *above;
    const int n = static_cast<int>(fan.size());
    const int positions = fanPeriod(topology, fan, v);
    const auto ahead = [&](int x) { return (x - first + positions) % positions; };
    const int span = ahead(last) == 0 ? positions : ahead(last);
    for (int i = 0; i < n; ++i)
    {
      const int offset = ahead(2 * i + 1);
      if (offset <= 0 || offset >= span)
      {
        blocked[HalfedgeTopology::face(fan[i])] = true;
      }
    }
  }

  const TraceContext& context_;
  const std::vector<CutSegment>& segments_;
  const GeodesicPathFinder& finder_;
  GeodesicMethod method_;
};
} // namespace

std::vector<const GeodesicPath*> pointersTo(const std::vector<GeodesicPath>& geodesics)
{
  std::vector<const GeodesicPath*> pointers;
  for (const auto& geodesic : geodesics)
  {
    pointers.push_back(&geodesic);
  }
  return pointers;
}

std::vector<Meeting> meetingsOf(
  const std::vector<const GeodesicPath*>& geodesics, const TraceContext& context)
{
  const auto landmarkAt = landmarkAtVertex(context);
  const int n = static_cast<int>(geodesics.size());
  std::vector<Meeting> meetings;
  FirstAtVertex segmentAtVertex;
  Traversal traversal;
  for (int s = 0; s < n; ++s)
  {
    if (geodesics[s])
    {
      meetingsAtVertices(geodesics, s, context, landmarkAt, segmentAtVertex, meetings);
      traverse(geodesics[s]->points, s, context.topology, traversal);
    }
  }
  for (int s = 0; s < n; ++s)
  {
    if (geodesics[s])
    {
      meetingsOnEdges(geodesics[s]->points, s, context.mesh, traversal, meetings);
    }
  }
  meetingsInTriangles(traversal, context.mesh, meetings);
  return meetings;
}

std::vector<int> separateSegments(std::vector<GeodesicPath>& geodesics,
  const std::vector<Meeting>& meetings, const TraceContext& context,
  const std::vector<CutSegment>& segments, const GeodesicPathFinder& finder, GeodesicMethod method)
{
  return SegmentRouter(context, segments, finder, method).separate(geodesics, meetings);
}

std::optional<GeodesicPath> traceOpenSegment(int s, const std::vector<GeodesicPath>& geodesics,
  const TraceContext& context, const std::vector<CutSegment>& segments,
  const GeodesicPathFinder& finder, GeodesicMethod method)
{
  return SegmentRouter(context, segments, finder, method).traceOpen(s, geodesics);
}

} // namespace densecorr
