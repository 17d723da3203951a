// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PathCutter.h"

#include "RefinedMesh.h"

#include "densecorr/HalfedgeTopology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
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

/// Whether chords (a0, a1) and (b0, b1) of one triangle, given as boundary
/// coordinates, cross: their ends interleave around the boundary.
bool chordsCross(double a0, double a1, double b0, double b1)
{
  if (a0 == b0 || a0 == b1 || a1 == b0 || a1 == b1)
  {
    return false;
  }
  auto ahead = [](double from, double x) { return std::fmod(x - from + 3.0, 3.0); };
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

/// Throws when two segments (or one segment with itself) touch or cross
/// anywhere but at shared landmarks (FORMATS.md).
void requireSeparatePaths(const std::vector<GeodesicPath>& geodesics,
  const std::vector<CutSegment>& segments, const std::vector<int>& vertexOfLandmark,
  const TriangleMesh& mesh, const HalfedgeTopology& topology, const CutInput& input,
  const std::string& meshName)
{
  std::unordered_map<int, int> landmarkAtVertex;
  for (int l = 0; l < static_cast<int>(vertexOfLandmark.size()); ++l)
  {
    landmarkAtVertex[vertexOfLandmark[l]] = l;
  }
  auto fail = [&](int s, int other, const Eigen::Vector3d& where)
  {
    std::string message = meshName + ": paths must not touch or cross away from landmarks, but " +
      describeSegment(input, segments[s]);
    message +=
      s == other ? " touches itself" : " and " + describeSegment(input, segments[other]) + " meet";
    throw Error(message + " near " + describePoint(where) +
      "; move or add landmarks so that the geodesics stay apart");
  };
  std::unordered_map<int, int> segmentAtVertex;
  std::unordered_map<std::uint64_t, int> segmentAlongEdge;
  struct Chord
  {
    int segment;
    double from, to;
  };
  std::unordered_map<int, std::vector<Chord>> chordsOfTriangle;
  for (int s = 0; s < static_cast<int>(geodesics.size()); ++s)
  {
    const auto& points = geodesics[s].points;
    for (std::size_t k = 1; k + 1 < points.size(); ++k)
    {
      if (!points[k].isVertex())
      {
        continue;
      }
      const int v = points[k].vertex;
      const auto landmark = landmarkAtVertex.find(v);
      if (landmark != landmarkAtVertex.end())
      {
        throw Error(meshName + ": " + describeSegment(input, segments[s]) +
          " passes through landmark " + quoted(input, landmark->second) +
          ", which would join paths there; move that landmark or add it to the path");
      }
      const auto [it, inserted] = segmentAtVertex.emplace(v, s);
      if (!inserted)
      {
        fail(s, it->second, mesh.points.row(v).transpose());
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
      const int f = sharedTriangle(p, q, topology);
      if (f < 0)
      {
        throw Error("internal error: consecutive geodesic points share no triangle");
      }
      chordsOfTriangle[f].push_back(
        {s, boundaryCoordinate(p, f, topology), boundaryCoordinate(q, f, topology)});
    }
  }
  for (int s = 0; s < static_cast<int>(geodesics.size()); ++s)
  {
    for (const auto& p : geodesics[s].points)
    {
      if (p.isVertex())
      {
        continue;
      }
      const auto along = segmentAlongEdge.find(edgeKey(p.edgeTail, p.edgeHead));
      if (along != segmentAlongEdge.end())
      {
        fail(s, along->second, position(mesh, p));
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
            centre += mesh.points.row(mesh.triangles(f, k)).transpose() / 3.0;
          }
          fail(chords[i].segment, chords[j].segment, centre);
        }
      }
    }
  }
}

std::vector<GeodesicPath> traceSegments(std::vector<CutSegment>& segments,
  const std::vector<int>& vertexOfLandmark, const TriangleMesh& mesh,
  const HalfedgeTopology& topology, const CutInput& input, const CutOptions& options,
  const std::string& meshName)
{
  const GeodesicPathFinder finder(mesh, topology);
  std::vector<GeodesicPath> geodesics;
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    auto& segment = segments[s];
    try
    {
      geodesics.push_back(
        finder.find(vertexOfLandmark[segment.from], vertexOfLandmark[segment.to], options.method));
    }
    catch (const Error& error)
    {
      throw Error(
        meshName + ": no geodesic for " + describeSegment(input, segment) + ": " + error.what());
    }
    segment.length = geodesics.back().length;
    report(options, 0.1 + 0.5 * static_cast<double>(s + 1) / segments.size());
  }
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
    const auto geodesics = traceSegments(
      result.segments, vertexOfLandmark, withLandmarks, topology, input, options, meshName);
    requireSeparatePaths(
      geodesics, result.segments, vertexOfLandmark, withLandmarks, topology, input, meshName);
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
