// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PathCutter.h"

#include "RefinedMesh.h"
#include "SegmentRouting.h"

#include "densecorr/HalfedgeTopology.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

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
  text << "segment " << quoted(input, segment.from) << "-" << quoted(input, segment.to);
  if (segment.openPath >= 0)
  {
    text << " (open path " << segment.openPath << ")";
    return text.str();
  }
  text << " (closed path";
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

/// The segments of all closed paths, a segment two paths share once, then
/// those of the open paths.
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
  for (int p = 0; p < static_cast<int>(input.openPaths.size()); ++p)
  {
    const auto& path = input.openPaths[p];
    for (std::size_t k = 1; k < path.size(); ++k)
    {
      CutSegment segment;
      segment.from = path[k - 1];
      segment.to = path[k];
      segment.openPath = p;
      segments.push_back(segment);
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

/// The geodesic of each closed-path segment, in order.
std::vector<GeodesicPath> traceClosedSegments(std::vector<CutSegment>& segments,
  const TraceContext& context, const GeodesicPathFinder& finder, const CutOptions& options)
{
  std::vector<GeodesicPath> geodesics;
  for (std::size_t s = 0; s < segments.size() && segments[s].openPath < 0; ++s)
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
  return geodesics;
}

/// Appends the route of each open-path segment to `geodesics`: one traced
/// after every segment before it (traceOpenSegment), or where the paths
/// leave no room, its geodesic. Returns whether any is a geodesic, which
/// the other paths may still have to make room for.
bool traceOpenSegments(std::vector<CutSegment>& segments, std::vector<GeodesicPath>& geodesics,
  const TraceContext& context, const GeodesicPathFinder& finder, const CutOptions& options)
{
  bool unrouted = false;
  for (std::size_t s = geodesics.size(); s < segments.size(); ++s)
  {
    auto& segment = segments[s];
    auto route =
      traceOpenSegment(static_cast<int>(s), geodesics, context, segments, finder, options.method);
    if (!route)
    {
      unrouted = true;
      route = finder.find(context.vertexOfLandmark[segment.from],
        context.vertexOfLandmark[segment.to], options.method);
    }
    segment.length = route->length;
    geodesics.push_back(std::move(*route));
    report(options, 0.1 + 0.4 * static_cast<double>(s + 1) / segments.size());
  }
  return unrouted;
}

/// Routes the segments whose geodesics meet others round them (see
/// SegmentRouter); returns those it routed.
std::vector<int> separateMeetingSegments(const std::vector<CutSegment>& segments,
  std::vector<GeodesicPath>& geodesics, const TraceContext& context,
  const GeodesicPathFinder& finder, const CutOptions& options)
{
  const auto meetings = meetingsOf(pointersTo(geodesics), context);
  if (meetings.empty())
  {
    return {};
  }
  return separateSegments(geodesics, meetings, context, segments, finder, options.method);
}

/// The geodesics of all segments: those of closed paths, the ones that
/// would meet others routed round them; then the open paths' routes, which
/// keep clear of them, or where there is no room, their geodesics with
/// everything that meets them routed again. Each segment routed off its
/// geodesic is listed once in `warnings`, with both lengths.
std::vector<GeodesicPath> traceSegments(std::vector<CutSegment>& segments,
  const TraceContext& context, const CutOptions& options, std::vector<std::string>& warnings)
{
  const GeodesicPathFinder finder(context.mesh, context.topology);
  std::vector<GeodesicPath> geodesics = traceClosedSegments(segments, context, finder, options);
  std::set<int> routed;
  for (const int s : separateMeetingSegments(segments, geodesics, context, finder, options))
  {
    routed.insert(s);
  }
  if (traceOpenSegments(segments, geodesics, context, finder, options))
  {
    for (const int s : separateMeetingSegments(segments, geodesics, context, finder, options))
    {
      routed.insert(s);
    }
  }
  for (const int s : routed)
  {
    std::ostringstream message;
    message << context.meshName << ": " << describeSegment(context.input, segments[s])
            << " was routed round the paths its geodesic would meet: length " << geodesics[s].length
            << " instead of " << segments[s].length;
    warnings.push_back(message.str());
    segments[s].length = geodesics[s].length;
  }
  requireSeparatePaths(geodesics, segments, context);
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

/// Traces the segments' geodesics on the mesh with the landmarks in it and
/// inserts them as edge chains, one per segment.
std::vector<std::vector<int>> insertSegmentPaths(RefinedMesh& refined, CutResult& result,
  const CutInput& input, const std::vector<int>& vertexOfLandmark, const CutOptions& options,
  const std::string& meshName)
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
  return refined.insertPaths(paths, topology);
}

/// Gives each segment its chain's points on the uncut mesh; returns the
/// chains' edges, which the cut opens.
std::set<std::uint64_t> recordSegmentPoints(
  CutResult& result, const std::vector<std::vector<int>>& chains)
{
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
  return cutEdges;
}

/// Ties each vertex of the cut mesh to the uncut vertex it copies, the input
/// vertex (if any) and triangle it lies in, and its landmark.
void mapCutPoints(CutResult& result, const RefinedMesh& refined, int inputVertexCount,
  int uncutCount, const std::vector<int>& vertexOfLandmark, const std::vector<int>& copied)
{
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
    result.originalPoint[v] = uncut < inputVertexCount ? uncut : -1;
    result.inputTriangle[v] = refined.inputTriangle(uncut);
    result.inputBarycentric.row(v) = refined.inputBarycentric(uncut).transpose();
    result.landmarkOfPoint[v] = landmarkAtUncut[uncut];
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
  input.openPaths = file.openPaths;
  return input;
}

CutResult cutAlongPaths(const TriangleMesh& mesh, const CutInput& input, const CutOptions& options,
  const std::string& meshName)
{
  if (input.names.size() != input.landmarks.size())
  {
    throw Error("internal error: every landmark needs a name");
  }
  std::vector<std::string> openPathNames;
  for (std::size_t j = 0; j < input.openPaths.size(); ++j)
  {
    openPathNames.push_back("open path " + std::to_string(j));
  }
  checkOpenPaths(input.closedPaths, input.openPaths, input.names, meshName, openPathNames);
  report(options, 0.0);
  RefinedMesh refined(mesh);
  const std::vector<int> vertexOfLandmark = insertLandmarks(refined, input, options, meshName);
  report(options, 0.1);

  CutResult result;
  result.segments = segmentsOf(input);
  const std::vector<std::vector<int>> chains =
    insertSegmentPaths(refined, result, input, vertexOfLandmark, options, meshName);
  report(options, 0.75);

  result.mesh = refined.mesh();
  result.inputTriangleOfTriangle.resize(result.mesh.triangleCount());
  for (int f = 0; f < result.mesh.triangleCount(); ++f)
  {
    result.inputTriangleOfTriangle[f] = refined.parentTriangle(f);
  }
  const int uncutCount = result.mesh.vertexCount();
  const std::set<std::uint64_t> cutEdges = recordSegmentPoints(result, chains);
  const std::vector<int> copied = duplicateAlongCuts(result.mesh, cutEdges);
  report(options, 0.9);

  mapCutPoints(result, refined, mesh.vertexCount(), uncutCount, vertexOfLandmark, copied);
  result.parts = findParts(result.mesh, result.landmarkOfPoint, result.partOfTriangle);
  requireDisks(result, input, options, meshName);
  report(options, 1.0);
  return result;
}

} // namespace densecorr
