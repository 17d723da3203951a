// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PathCutter.h"

#include "RefinedMesh.h"

#include "densecorr/HalfedgeTopology.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

namespace densecorr
{

namespace
{
void report(const CutOptions& options, double fraction)
{
  if (options.progress)
  {
    options.progress(fraction);
  }
}

std::string quoted(const CutInput& input, int landmark)
{
  return "'" + input.names.at(landmark) + "'";
}

std::string describeSegment(const CutInput& input, const CutSegment& segment)
{
  std::ostringstream text;
  text << "segment " << quoted(input, segment.from) << "-" << quoted(input, segment.to)
       << " (closed path";
  for (std::size_t i = 0; i < segment.paths.size(); ++i)
  {
    text << (i ? ", " : " ") << segment.paths[i];
  }
  text << ")";
  return text.str();
}

std::string describePoint(const Eigen::Vector3d& x)
{
  std::ostringstream text;
  text << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return text.str();
}

/// The segments of all closed paths; a segment two paths share is one.
std::vector<CutSegment> segmentsOf(const CutInput& input)
{
  std::vector<CutSegment> segments;
  std::map<std::pair<int, int>, int> byEnds;
  for (int p = 0; p < static_cast<int>(input.closedPaths.size()); ++p)
  {
    const auto& path = input.closedPaths[p];
    for (std::size_t k = 0; k < path.size(); ++k)
    {
      const int from = path[k];
      const int to = path[(k + 1) % path.size()];
      const auto key = std::minmax(from, to);
      const auto [it, inserted] = byEnds.emplace(key, static_cast<int>(segments.size()));
      if (inserted)
      {
        CutSegment segment;
        segment.from = from;
        segment.to = to;
        segments.push_back(segment);
      }
      auto& paths = segments[it->second].paths;
      if (std::find(paths.begin(), paths.end(), p) == paths.end())
      {
        paths.push_back(p);
      }
    }
  }
  return segments;
}

std::vector<int> insertLandmarks(RefinedMesh& refined, const CutInput& input,
  const CutOptions& options, const std::string& meshName)
{
  std::vector<int> vertexOfLandmark;
  std::map<int, int> landmarkAtVertex;
  for (int l = 0; l < static_cast<int>(input.landmarks.size()); ++l)
  {
    const int v = refined.insert(input.landmarks[l], options.snap);
    const auto [it, inserted] = landmarkAtVertex.emplace(v, l);
    if (!inserted)
    {
      throw Error(meshName + ": landmarks " + quoted(input, it->second) + " and " +
        quoted(input, l) + " fall on the same vertex " + describePoint(refined.point(v)) +
        "; move one of them or remove it");
    }
    vertexOfLandmark.push_back(v);
  }
  return vertexOfLandmark;
}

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

/// The mesh the segments are traced on (landmarks inserted as vertices).
struct TraceContext
{
  const TriangleMesh& mesh;
  const HalfedgeTopology& topology;
  const CutInput& input;
  const std::vector<int>& vertexOfLandmark;
  const std::string& meshName;
};

/// A place where a segment meets another one or itself, or passes through a
/// landmark, which FORMATS.md forbids.
struct Meeting
{
  int segment = -1;
  /// The segment met (`segment` itself when it touches itself), or -1 when
  /// it passes through `landmark` instead.
  int other = -1;
  int landmark = -1;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  /// The segments cross there (rather than touch): no detour of either near
  /// there can part them.
  bool crossing = false;
};

std::vector<const GeodesicPath*> pointersTo(const std::vector<GeodesicPath>& geodesics)
{
  std::vector<const GeodesicPath*> pointers;
  for (const auto& geodesic : geodesics)
  {
    pointers.push_back(&geodesic);
  }
  return pointers;
}

/// Every meeting of the traced segments (nullptr: not traced) anywhere but at
/// the landmarks they end at.
std::vector<Meeting> meetingsOf(
  const std::vector<const GeodesicPath*>& geodesics, const TraceContext& context)
{
  std::unordered_map<int, int> landmarkAtVertex;
  for (int l = 0; l < static_cast<int>(context.vertexOfLandmark.size()); ++l)
  {
    landmarkAtVertex[context.vertexOfLandmark[l]] = l;
  }
  std::vector<Meeting> meetings;
  /// Segment and point index of the first segment through each vertex.
  std::unordered_map<int, std::pair<int, std::size_t>> segmentAtVertex;
  std::unordered_map<std::uint64_t, int> segmentAlongEdge;
  struct Chord
  {
    int segment;
    double from, to;
  };
  std::unordered_map<int, std::vector<Chord>> chordsOfTriangle;
  for (int s = 0; s < static_cast<int>(geodesics.size()); ++s)
  {
    if (!geodesics[s])
    {
      continue;
    }
    const auto& points = geodesics[s]->points;
    for (std::size_t k = 1; k + 1 < points.size(); ++k)
    {
      if (!points[k].isVertex())
      {
        continue;
      }
      const int v = points[k].vertex;
      const Eigen::Vector3d where = context.mesh.points.row(v).transpose();
      const auto landmark = landmarkAtVertex.find(v);
      if (landmark != landmarkAtVertex.end())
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
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
    {
      const PathPoint& p = points[k];
      const PathPoint& q = points[k + 1];
      if (p.isVertex() && q.isVertex())
      {
        segmentAlongEdge[edgeKey(p.vertex, q.vertex)] = s;
        continue;
      }
      const bool alongEdge = p.isVertex() ? (p.vertex == q.edgeTail || p.vertex == q.edgeHead)
        : q.isVertex()                    ? (q.vertex == p.edgeTail || q.vertex == p.edgeHead)
                       : edgeKey(p.edgeTail, p.edgeHead) == edgeKey(q.edgeTail, q.edgeHead);
      if (alongEdge)
      {
        continue;
      }
      const int f = sharedTriangle(p, q, context.topology);
      if (f < 0)
      {
        throw Error("internal error: consecutive geodesic points share no triangle");
      }
      chordsOfTriangle[f].push_back({s, boundaryCoordinate(p, f, context.topology),
        boundaryCoordinate(q, f, context.topology)});
    }
  }
  for (int s = 0; s < static_cast<int>(geodesics.size()); ++s)
  {
    if (!geodesics[s])
    {
      continue;
    }
    for (const auto& p : geodesics[s]->points)
    {
      const auto along = p.isVertex() ? segmentAlongEdge.end()
                                      : segmentAlongEdge.find(edgeKey(p.edgeTail, p.edgeHead));
      if (along != segmentAlongEdge.end())
      {
        meetings.push_back({s, along->second, -1, position(context.mesh, p)});
      }
    }
  }
  for (const auto& [f, chords] : chordsOfTriangle)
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
            centre += context.mesh.points.row(context.mesh.triangles(f, k)).transpose() / 3.0;
          }
          meetings.push_back({chords[i].segment, chords[j].segment, -1, centre, true});
        }
      }
    }
  }
  return meetings;
}

/// Throws when two segments (or one segment with itself) touch or cross
/// anywhere but at shared landmarks (FORMATS.md).
void requireSeparatePaths(const std::vector<GeodesicPath>& geodesics,
  const std::vector<CutSegment>& segments, const TraceContext& context)
{
  const auto meetings = meetingsOf(pointersTo(geodesics), context);
  if (meetings.empty())
  {
    return;
  }
  // A crossing says more than a touch next to it.
  const auto crossing =
    std::find_if(meetings.begin(), meetings.end(), [](const Meeting& m) { return m.crossing; });
  const Meeting& m = crossing == meetings.end() ? meetings.front() : *crossing;
  const auto& input = context.input;
  if (m.other < 0)
  {
    throw Error(context.meshName + ": " + describeSegment(input, segments[m.segment]) +
      " passes through landmark " + quoted(input, m.landmark) +
      ", which would join paths there; move that landmark or add it to the path");
  }
  std::string message = context.meshName +
    ": paths must not touch or cross away from landmarks, but " +
    describeSegment(input, segments[m.segment]);
  message += m.segment == m.other
    ? (m.crossing ? " crosses itself" : " touches itself")
    : " and " + describeSegment(input, segments[m.other]) + (m.crossing ? " cross" : " meet");
  throw Error(message + " near " + describePoint(m.where) +
    ", and no route between their landmarks keeps them apart; move or add landmarks so that "
    "the geodesics stay apart");
}

/// Reroutes segments whose geodesics meet others (typically the two
/// segments out to a fingertip and back, which run up the same side of the
/// finger) so that each keeps clear of the segments placed before it.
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
        meets ? routeAround(s, free[s], placed) : std::optional<GeodesicPath>{};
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
    int s, const GeodesicPath& free, const Placed& placed) const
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
  /// placed segments that s's geodesic does not leave by.
  std::vector<bool> blockedFor(
    int s, const GeodesicPath& free, const Placed& placed, bool keepGap) const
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
    blockOtherSectors(s, segments_[s].from, free, placed, blocked);
    blockOtherSectors(s, segments_[s].to, free, placed, blocked);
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

/// The geodesics of all segments, those that would meet others routed round
/// them (see SegmentRouter); each detour is listed in `warnings`.
std::vector<GeodesicPath> traceSegments(std::vector<CutSegment>& segments,
  const TraceContext& context, const CutOptions& options, std::vector<std::string>& warnings)
{
  const GeodesicPathFinder finder(context.mesh, context.topology);
  std::vector<GeodesicPath> geodesics;
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    auto& segment = segments[s];
    try
    {
      geodesics.push_back(finder.find(context.vertexOfLandmark[segment.from],
        context.vertexOfLandmark[segment.to], options.method));
    }
    catch (const Error& error)
    {
      throw Error(context.meshName + ": no geodesic for " +
        describeSegment(context.input, segment) + ": " + error.what());
    }
    segment.length = geodesics.back().length;
    report(options, 0.1 + 0.4 * static_cast<double>(s + 1) / segments.size());
  }
  const auto meetings = meetingsOf(pointersTo(geodesics), context);
  if (!meetings.empty())
  {
    const SegmentRouter router(context, segments, finder, options.method);
    for (const int s : router.separate(geodesics, meetings))
    {
      std::ostringstream message;
      message << context.meshName << ": " << describeSegment(context.input, segments[s])
              << " was routed round the paths its geodesic would meet: length "
              << geodesics[s].length << " instead of " << segments[s].length;
      warnings.push_back(message.str());
      segments[s].length = geodesics[s].length;
    }
    requireSeparatePaths(geodesics, segments, context);
  }
  report(options, 0.6);
  return geodesics;
}

/// Duplicates every vertex on a cut once per wedge of triangles between cut
/// edges, so that the parts come apart. Returns, per new vertex, the vertex
/// it copies.
std::vector<int> duplicateAlongCuts(TriangleMesh& mesh, const std::set<std::uint64_t>& cutEdges)
{
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  std::vector<bool> onCut(mesh.vertexCount(), false);
  for (const auto key : cutEdges)
  {
    onCut[static_cast<int>(key & 0xffffffffu)] = true;
    onCut[static_cast<int>(key >> 32)] = true;
  }
  auto isCut = [&](int h)
  { return cutEdges.count(edgeKey(topology.tail(h), topology.head(h))) > 0; };
  std::vector<int> copied;
  const int originalCount = mesh.vertexCount();
  for (int v = 0; v < originalCount; ++v)
  {
    if (!onCut[v])
    {
      continue;
    }
    int start = topology.outgoing(v);
    if (!topology.isBoundaryVertex(v))
    {
      topology.forEachOutgoing(v,
        [&](int h)
        {
          if (isCut(h))
          {
            start = h;
          }
        });
    }
    int current = v;
    for (int h = start;;)
    {
      if (h != start && isCut(h))
      {
        current = originalCount + static_cast<int>(copied.size());
        copied.push_back(v);
      }
      mesh.triangles(HalfedgeTopology::face(h), h % 3) = current;
      h = topology.nextOutgoing(h);
      if (h < 0 || h == start)
      {
        break;
      }
    }
  }
  mesh.points.conservativeResize(originalCount + static_cast<int>(copied.size()), 3);
  for (std::size_t c = 0; c < copied.size(); ++c)
  {
    mesh.points.row(originalCount + static_cast<int>(c)) = mesh.points.row(copied[c]);
  }
  return copied;
}

/// Labels the connected parts of the cut mesh and measures their topology.
std::vector<CutPart> findParts(
  const TriangleMesh& mesh, const Indices& landmarkOfPoint, Indices& partOfTriangle)
{
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const int triangles = mesh.triangleCount();
  const int parts = topology.labelComponents(partOfTriangle);
  std::vector<CutPart> result(parts);
  std::vector<int> boundaryHalfedges(parts, 0);
  std::vector<int> partOfVertex(mesh.vertexCount(), -1);
  for (int f = 0; f < triangles; ++f)
  {
    auto& part = result[partOfTriangle[f]];
    ++part.triangles;
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.triangles(f, k);
      if (partOfVertex[v] < 0)
      {
        partOfVertex[v] = partOfTriangle[f];
        ++part.vertices;
        if (landmarkOfPoint[v] >= 0)
        {
          part.landmarks.push_back(landmarkOfPoint[v]);
        }
      }
      if (topology.isBoundary(HalfedgeTopology::halfedge(f, k)))
      {
        ++boundaryHalfedges[partOfTriangle[f]];
      }
    }
  }
  std::vector<bool> visited(topology.halfedgeCount(), false);
  for (int h = 0; h < topology.halfedgeCount(); ++h)
  {
    if (!topology.isBoundary(h) || visited[h])
    {
      continue;
    }
    ++result[partOfTriangle[HalfedgeTopology::face(h)]].boundaryLoops;
    for (int g = h; !visited[g]; g = topology.outgoing(topology.head(g)))
    {
      visited[g] = true;
    }
  }
  for (int p = 0; p < parts; ++p)
  {
    auto& part = result[p];
    const int edges = (3 * part.triangles + boundaryHalfedges[p]) / 2;
    part.eulerCharacteristic = part.vertices - edges + part.triangles;
    part.genus = (2 - part.eulerCharacteristic - part.boundaryLoops) / 2;
    std::sort(part.landmarks.begin(), part.landmarks.end());
    part.landmarks.erase(
      std::unique(part.landmarks.begin(), part.landmarks.end()), part.landmarks.end());
  }
  return result;
}

void requireDisks(
  CutResult& result, const CutInput& input, const CutOptions& options, const std::string& meshName)
{
  for (std::size_t p = 0; p < result.parts.size(); ++p)
  {
    const auto& part = result.parts[p];
    if (part.isDisk())
    {
      continue;
    }
    std::ostringstream message;
    message << meshName << ": part " << p << " (landmarks";
    for (const int l : part.landmarks)
    {
      message << " " << quoted(input, l);
    }
    if (part.landmarks.empty())
    {
      message << " none";
    }
    message << "; " << part.triangles << " triangles) is not a topological disk: genus "
            << part.genus << " with " << part.boundaryLoops << " boundary loop"
            << (part.boundaryLoops == 1 ? "" : "s");
    if (!options.allowNonDiskParts)
    {
      message << ". Add closed paths that cut it into disks (a closed surface of genus g needs "
                 "paths forming a cut graph), or allow non-disk parts";
      throw Error(message.str());
    }
    result.warnings.push_back(message.str());
  }
}
} // namespace

CutInput makeCutInput(
  const LandmarkFile& file, Side side, const TriangleMesh& mesh, const std::string& meshName)
{
  CutInput input;
  input.landmarks = resolveLandmarks(file, side, mesh, meshName);
  for (const auto& landmark : file.landmarks)
  {
    input.names.push_back(landmark.name);
  }
  input.closedPaths = file.closedPaths;
  return input;
}

CutResult cutAlongPaths(const TriangleMesh& mesh, const CutInput& input, const CutOptions& options,
  const std::string& meshName)
{
  if (input.names.size() != input.landmarks.size())
  {
    throw Error("internal error: every landmark needs a name");
  }
  report(options, 0.0);
  RefinedMesh refined(mesh);
  const std::vector<int> vertexOfLandmark = insertLandmarks(refined, input, options, meshName);
  report(options, 0.1);

  CutResult result;
  result.segments = segmentsOf(input);
  std::vector<std::vector<int>> chains;
  {
    const TriangleMesh withLandmarks = refined.mesh();
    const HalfedgeTopology topology(withLandmarks.triangles, withLandmarks.vertexCount());
    const TraceContext context{withLandmarks, topology, input, vertexOfLandmark, meshName};
    const auto geodesics = traceSegments(result.segments, context, options, result.warnings);
    std::vector<std::vector<PathPoint>> paths;
    for (const auto& geodesic : geodesics)
    {
      paths.push_back(geodesic.points);
    }
    chains = refined.insertPaths(paths, topology);
  }
  report(options, 0.75);

  result.mesh = refined.mesh();
  result.inputTriangleOfTriangle.resize(result.mesh.triangleCount());
  for (int f = 0; f < result.mesh.triangleCount(); ++f)
  {
    result.inputTriangleOfTriangle[f] = refined.parentTriangle(f);
  }
  const int uncutCount = result.mesh.vertexCount();
  std::set<std::uint64_t> cutEdges;
  for (std::size_t s = 0; s < chains.size(); ++s)
  {
    auto& segment = result.segments[s];
    segment.uncutPoints = chains[s];
    segment.points.resize(static_cast<Eigen::Index>(chains[s].size()), 3);
    for (std::size_t k = 0; k < chains[s].size(); ++k)
    {
      segment.points.row(static_cast<Eigen::Index>(k)) = result.mesh.points.row(chains[s][k]);
      if (k > 0)
      {
        cutEdges.insert(edgeKey(chains[s][k - 1], chains[s][k]));
      }
    }
  }
  const std::vector<int> copied = duplicateAlongCuts(result.mesh, cutEdges);
  report(options, 0.9);

  const int vertices = result.mesh.vertexCount();
  result.originalPoint.resize(vertices);
  result.inputTriangle.resize(vertices);
  result.inputBarycentric.resize(vertices, 3);
  result.uncutPoint.resize(vertices);
  result.landmarkOfPoint.setConstant(vertices, -1);
  std::vector<int> landmarkAtUncut(uncutCount, -1);
  for (int l = 0; l < static_cast<int>(vertexOfLandmark.size()); ++l)
  {
    landmarkAtUncut[vertexOfLandmark[l]] = l;
  }
  for (int v = 0; v < vertices; ++v)
  {
    const int uncut = v < uncutCount ? v : copied[v - uncutCount];
    result.uncutPoint[v] = uncut;
    result.originalPoint[v] = uncut < mesh.vertexCount() ? uncut : -1;
    result.inputTriangle[v] = refined.inputTriangle(uncut);
    result.inputBarycentric.row(v) = refined.inputBarycentric(uncut).transpose();
    result.landmarkOfPoint[v] = landmarkAtUncut[uncut];
  }
  result.parts = findParts(result.mesh, result.landmarkOfPoint, result.partOfTriangle);
  requireDisks(result, input, options, meshName);
  report(options, 1.0);
  return result;
}

} // namespace densecorr
