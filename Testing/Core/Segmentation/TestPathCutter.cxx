// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/HalfedgeTopology.h"
#include "densecorr/Landmarks.h"
#include "densecorr/PathCutter.h"
#include "densecorr/SegmentedMesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

SurfacePoint atVertex(const TriangleMesh& mesh, int v)
{
  SurfacePoint p;
  p.vertex = v;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.triangles(f, k) == v)
      {
        p.triangle = f;
        p.barycentric = Eigen::Vector3d::Unit(k);
        return p;
      }
    }
  }
  return p;
}

/// A cut input with landmarks at the given vertices, named after their index.
CutInput vertexLandmarks(const TriangleMesh& mesh, const std::vector<int>& vertices,
  const std::vector<std::vector<int>>& paths)
{
  CutInput input;
  for (std::size_t l = 0; l < vertices.size(); ++l)
  {
    input.landmarks.push_back(atVertex(mesh, vertices[l]));
    input.names.push_back("L" + std::to_string(l));
  }
  input.closedPaths = paths;
  return input;
}

/// Properties every cut must have, whatever the mesh and paths.
void expectConsistentCut(const TriangleMesh& input, const CutResult& cut)
{
  const double scale = input.points.cwiseAbs().maxCoeff();
  // Input points keep their ids and positions.
  for (int v = 0; v < input.vertexCount(); ++v)
  {
    ASSERT_EQ(cut.originalPoint[v], v);
    ASSERT_LT((cut.mesh.points.row(v) - input.points.row(v)).norm(), 1e-12 * scale);
  }
  // Every point lies where its input location says, copies included.
  for (int v = 0; v < cut.mesh.vertexCount(); ++v)
  {
    const int f = cut.inputTriangle[v];
    ASSERT_GE(f, 0);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_GE(cut.inputBarycentric(v, k), -1e-12);
      x += cut.inputBarycentric(v, k) * input.points.row(input.triangles(f, k)).transpose();
    }
    ASSERT_LT((x - cut.mesh.points.row(v).transpose()).norm(), 1e-9 * scale) << "point " << v;
    const int uncut = cut.uncutPoint[v];
    ASSERT_LT((cut.mesh.points.row(uncut) - cut.mesh.points.row(v)).norm(), 1e-12 * scale);
  }
  // Refinement neither adds nor loses surface, and makes no flipped triangle:
  // each piece's normal agrees with its input triangle's.
  EXPECT_NEAR(dt::surfaceArea(cut.mesh), dt::surfaceArea(input), 1e-9 * dt::surfaceArea(input));
  for (int f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    auto normal = [](const TriangleMesh& m, int t)
    {
      const Eigen::Vector3d a = m.points.row(m.triangles(t, 0));
      const Eigen::Vector3d b = m.points.row(m.triangles(t, 1));
      const Eigen::Vector3d c = m.points.row(m.triangles(t, 2));
      return Eigen::Vector3d((b - a).cross(c - a));
    };
    const Eigen::Vector3d piece = normal(cut.mesh, f);
    const Eigen::Vector3d whole = normal(input, cut.inputTriangleOfTriangle[f]);
    ASSERT_GT(piece.dot(whole), 0.0) << "triangle " << f << " is flipped or degenerate";
  }
  // The result is a valid oriented manifold, and its parts are what was measured.
  const HalfedgeTopology topology(cut.mesh.triangles, cut.mesh.vertexCount());
  for (int f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int twin = topology.opposite(HalfedgeTopology::halfedge(f, k));
      if (twin >= 0)
      {
        ASSERT_EQ(cut.partOfTriangle[HalfedgeTopology::face(twin)], cut.partOfTriangle[f]);
      }
    }
  }
}

/// The landmark sets of the parts, for comparisons.
std::multiset<std::vector<int>> partLandmarks(const CutResult& cut)
{
  std::multiset<std::vector<int>> sets;
  for (const auto& part : cut.parts)
  {
    sets.insert(part.landmarks);
  }
  return sets;
}

/// A unit sphere with a thin finger (radius 0.12) growing from its north pole
/// and bent through 150 degrees towards +x; the fingertip is vertex 0. A
/// geodesic up the finger hugs the inside of the bend (longitude 0).
TriangleMesh bentFinger(int around, int rings)
{
  constexpr double radius = 0.12;
  constexpr double bendRadius = 0.6;
  constexpr double bend = 150.0 * M_PI / 180.0;
  // Fractions of the latitude range taken by the tip cap and by the shaft.
  constexpr double capEnd = 0.06;
  constexpr double shaftEnd = 0.5;
  auto place = [&](double theta, double phi)
  {
    const double u = theta / M_PI;
    if (u >= shaftEnd)
    {
      const double start = std::asin(radius);
      const double alpha = start + (u - shaftEnd) / (1.0 - shaftEnd) * (M_PI - start);
      return Eigen::RowVector3d(
        std::sin(alpha) * std::cos(phi), std::sin(alpha) * std::sin(phi), std::cos(alpha));
    }
    const double s = u >= capEnd ? (shaftEnd - u) / (shaftEnd - capEnd) : 1.0;
    const double a = bend * s;
    const Eigen::RowVector3d centre(
      bendRadius * (1.0 - std::cos(a)), 0.0, 1.0 + bendRadius * std::sin(a));
    const Eigen::RowVector3d inward(std::cos(a), 0.0, -std::sin(a));
    const Eigen::RowVector3d side(0.0, 1.0, 0.0);
    const Eigen::RowVector3d ahead(std::sin(a), 0.0, std::cos(a));
    const double beta = u >= capEnd ? M_PI / 2 : u / capEnd * M_PI / 2;
    return Eigen::RowVector3d(centre +
      radius *
        (std::sin(beta) * (std::cos(phi) * inward + std::sin(phi) * side) +
          std::cos(beta) * ahead));
  };
  return dt::latitudeLongitudeSphere(around, rings, place);
}

/// The vertex nearest x.
int nearestVertex(const TriangleMesh& mesh, const Eigen::Vector3d& x)
{
  Eigen::Index nearest = 0;
  (mesh.points.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  return static_cast<int>(nearest);
}

/// Triangles of the cut mesh with corners on both segments a and b, other
/// than at their shared landmarks: zero when a triangle's gap parts them.
int trianglesJoining(const CutResult& cut, const CutSegment& a, const CutSegment& b)
{
  const auto interior = [](const CutSegment& segment)
  { return std::set<int>(segment.uncutPoints.begin() + 1, segment.uncutPoints.end() - 1); };
  const std::set<int> onA = interior(a);
  const std::set<int> onB = interior(b);
  std::set<int> shared;
  for (const int p : {a.uncutPoints.front(), a.uncutPoints.back()})
  {
    if (p == b.uncutPoints.front() || p == b.uncutPoints.back())
    {
      shared.insert(p);
    }
  }
  int joining = 0;
  for (int f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    bool touchesA = false;
    bool touchesB = false;
    bool touchesShared = false;
    for (int k = 0; k < 3; ++k)
    {
      const int p = cut.uncutPoint[cut.mesh.triangles(f, k)];
      touchesA = touchesA || onA.count(p) > 0;
      touchesB = touchesB || onB.count(p) > 0;
      touchesShared = touchesShared || shared.count(p) > 0;
    }
    joining += touchesA && touchesB && !touchesShared ? 1 : 0;
  }
  return joining;
}

/// The segments of a cut along one closed path that its warnings say were
/// rerouted.
std::vector<std::size_t> reroutedSegments(const CutResult& cut, const LandmarkFile& file)
{
  std::vector<std::size_t> rerouted;
  for (std::size_t s = 0; s < cut.segments.size(); ++s)
  {
    const auto& segment = cut.segments[s];
    const std::string described =
      "'" + file.landmarks[segment.from].name + "'-'" + file.landmarks[segment.to].name + "'";
    if (std::any_of(cut.warnings.begin(), cut.warnings.end(),
          [&](const std::string& warning) { return warning.find(described) != std::string::npos; }))
    {
      rerouted.push_back(s);
    }
  }
  return rerouted;
}

/// Each rerouted segment of a cut along one closed path through vertex
/// landmarks is no longer than
/// `slack` times its geodesic and keeps a triangle's gap from the segments
/// before and after it; at least one was rerouted.
void expectReroutedApart(
  const TriangleMesh& mesh, const CutResult& cut, const LandmarkFile& file, double slack)
{
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  const auto rerouted = reroutedSegments(cut, file);
  EXPECT_FALSE(rerouted.empty()) << "the geodesics should have met";
  const std::size_t n = cut.segments.size();
  for (const std::size_t s : rerouted)
  {
    const auto& segment = cut.segments[s];
    const double geodesic =
      finder.find(segment.uncutPoints.front(), segment.uncutPoints.back()).length;
    EXPECT_LE(segment.length, slack * geodesic) << "segment " << s;
    for (const std::size_t t : {(s + 1) % n, (s + n - 1) % n})
    {
      EXPECT_EQ(trianglesJoining(cut, segment, cut.segments[t]), 0)
        << "rerouted segment " << s << " and segment " << t;
    }
  }
}

/// The segment from landmark `from` to `to` (either direction).
const CutSegment& segmentBetween(const CutResult& cut, int from, int to)
{
  for (const auto& segment : cut.segments)
  {
    if (std::minmax(segment.from, segment.to) == std::minmax(from, to))
    {
      return segment;
    }
  }
  throw Error("no segment between the landmarks");
}
} // namespace

TEST(PathCutter, SphereCutByOnePathGivesTwoDisks)
{
  const auto mesh = dt::cgalMesh("sphere");
  const auto file = readLandmarks(dt::testingDataPath("sphere.landmarks.json"));
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    CutOptions options;
    options.method = method;
    const auto cut =
      cutAlongPaths(mesh, makeCutInput(file, Side::Source, mesh, "sphere"), options, "sphere");
    expectConsistentCut(mesh, cut);
    ASSERT_EQ(cut.parts.size(), 2u);
    for (const auto& part : cut.parts)
    {
      EXPECT_TRUE(part.isDisk()) << part.eulerCharacteristic << " " << part.boundaryLoops;
    }
    // Both halves hold the five path landmarks; north and south one each.
    const std::multiset<std::vector<int>> expected{{0, 1, 2, 3, 4, 5}, {0, 1, 2, 3, 4, 6}};
    EXPECT_EQ(partLandmarks(cut), expected);
    // The equator through these landmarks is a great circle of radius 0.5:
    // smooth geodesics add up to its length within the tessellation's error;
    // paths along the edges of this coarse sphere zig-zag, up to 10% longer.
    double length = 0.0;
    for (const auto& segment : cut.segments)
    {
      length += segment.length;
    }
    const double tolerance = method == GeodesicMethod::Smooth ? 0.03 : 0.1;
    EXPECT_NEAR(length, M_PI, tolerance * M_PI);
    // Path landmarks are duplicated by the cut (one copy per half).
    int copiesOfFirst = 0;
    for (int v = 0; v < cut.mesh.vertexCount(); ++v)
    {
      copiesOfFirst += cut.landmarkOfPoint[v] == 0;
    }
    EXPECT_EQ(copiesOfFirst, 2);
  }
}

TEST(PathCutter, FaceAndPointLandmarksBecomeVertices)
{
  const auto mesh = dt::cgalMesh("sphere");
  const auto file = readLandmarks(dt::testingDataPath("sphere.landmarks.json"));
  const auto input = makeCutInput(file, Side::Source, mesh, "sphere");
  const auto cut = cutAlongPaths(mesh, input, {}, "sphere");
  // "south" is given on face 5 at (0.2, 0.3, 0.5): a new vertex there.
  int south = -1;
  for (int v = 0; v < cut.mesh.vertexCount(); ++v)
  {
    if (cut.landmarkOfPoint[v] == 6)
    {
      south = v;
    }
  }
  ASSERT_GE(south, mesh.vertexCount());
  EXPECT_EQ(cut.originalPoint[south], -1);
  EXPECT_EQ(cut.inputTriangle[south], 5);
  EXPECT_LT((cut.inputBarycentric.row(south) - Eigen::RowVector3d(0.2, 0.3, 0.5)).norm(), 1e-12);
  // The target side snaps the point (0.01, 0.02, -0.6) onto the surface.
  const auto target = makeCutInput(file, Side::Target, mesh, "sphere");
  const auto targetCut = cutAlongPaths(mesh, target, {}, "sphere");
  for (int v = 0; v < targetCut.mesh.vertexCount(); ++v)
  {
    if (targetCut.landmarkOfPoint[v] == 6)
    {
      EXPECT_LT(targetCut.mesh.points(v, 2), -0.45);
    }
  }
}

TEST(PathCutter, TorusCutByAMeridianAndTheEquatorIsOneDisk)
{
  // Genus 1: two loops meeting at one landmark form a cut graph.
  const auto mesh = dt::torus(2.0, 0.7, 48, 24);
  const int m = 24;
  const auto input = vertexLandmarks(
    mesh, {0, 8, 16, 8 * m, 16 * m, 24 * m, 32 * m, 40 * m}, {{0, 1, 2}, {0, 3, 4, 5, 6, 7}});
  const auto cut = cutAlongPaths(mesh, input, {}, "torus");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 1u);
  EXPECT_TRUE(cut.parts[0].isDisk());
  EXPECT_EQ(cut.parts[0].landmarks.size(), 8u);
  // The meeting landmark is cut into four corners of the disk.
  int copies = 0;
  for (int v = 0; v < cut.mesh.vertexCount(); ++v)
  {
    copies += cut.landmarkOfPoint[v] == 0;
  }
  EXPECT_EQ(copies, 4);
}

TEST(PathCutter, TorusCutByFourPatchBoundariesGivesFourDisks)
{
  // The paper's genus-one layout: four closed paths, each the boundary of a
  // patch, every segment shared by two paths.
  const int n = 64;
  const int m = 32;
  const auto mesh = dt::torus(2.0, 0.7, n, m);
  auto vertex = [&](int degreesU, int degreesV)
  { return (degreesU / 360.0 * n) * m + degreesV / 360.0 * m; };
  std::vector<int> vertices;
  std::map<std::pair<int, int>, int> landmark;
  auto at = [&](int u, int v)
  {
    u %= 360;
    v %= 360;
    const auto key = std::make_pair(u, v);
    if (!landmark.count(key))
    {
      landmark[key] = static_cast<int>(vertices.size());
      vertices.push_back(static_cast<int>(vertex(u, v)));
    }
    return landmark[key];
  };
  std::vector<std::vector<int>> paths;
  for (const int u0 : {0, 180})
  {
    for (const int v0 : {0, 180})
    {
      std::vector<int> path;
      for (int u = u0; u < u0 + 180; u += 45)
      {
        path.push_back(at(u, v0));
      }
      path.push_back(at(u0 + 180, v0));
      path.push_back(at(u0 + 180, v0 + 90));
      for (int u = u0 + 180; u > u0; u -= 45)
      {
        path.push_back(at(u, v0 + 180));
      }
      path.push_back(at(u0, v0 + 180));
      path.push_back(at(u0, v0 + 90));
      paths.push_back(path);
    }
  }
  const auto input = vertexLandmarks(mesh, vertices, paths);
  const auto cut = cutAlongPaths(mesh, input, {}, "torus");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 4u);
  std::set<std::vector<int>> distinct;
  for (const auto& part : cut.parts)
  {
    EXPECT_TRUE(part.isDisk());
    EXPECT_EQ(part.landmarks.size(), 12u);
    distinct.insert(part.landmarks);
  }
  EXPECT_EQ(distinct.size(), 4u);
  // 4 paths of 12 segments, each segment shared by two paths.
  EXPECT_EQ(cut.segments.size(), 24u);
  for (const auto& segment : cut.segments)
  {
    EXPECT_EQ(segment.paths.size(), 2u);
  }
}

TEST(PathCutter, DiskWithoutPathIsOnePart)
{
  const auto mesh = dt::grid(10, 8, 0.1);
  CutInput input;
  input.landmarks.push_back(atVertex(mesh, 40));
  input.names.push_back("centre");
  const auto cut = cutAlongPaths(mesh, input, {}, "grid");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 1u);
  EXPECT_TRUE(cut.parts[0].isDisk());
  EXPECT_EQ(cut.mesh.vertexCount(), mesh.vertexCount());
}

TEST(PathCutter, DiskCutByAPathGivesADiskAndAnAnnulusError)
{
  // A closed path inside a disk leaves an annulus outside: not a disk.
  const auto mesh = dt::grid(12, 12, 0.1);
  const auto input =
    vertexLandmarks(mesh, {3 * 13 + 3, 3 * 13 + 9, 9 * 13 + 9, 9 * 13 + 3}, {{0, 1, 2, 3}});
  try
  {
    cutAlongPaths(mesh, input, {}, "grid");
    FAIL() << "an annulus was accepted as a disk";
  }
  catch (const Error& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("is not a topological disk"), std::string::npos) << message;
    EXPECT_NE(message.find("2 boundary loops"), std::string::npos) << message;
  }
  CutOptions lenient;
  lenient.allowNonDiskParts = true;
  const auto cut = cutAlongPaths(mesh, input, lenient, "grid");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 2u);
  EXPECT_EQ(cut.warnings.size(), 1u);
  // The inner square is straight: each side is exactly 0.6 long.
  for (const auto& segment : cut.segments)
  {
    EXPECT_NEAR(segment.length, 0.6, 1e-9);
  }
}

TEST(PathCutter, ClosedMeshWithoutPathIsNotADisk)
{
  const auto mesh = dt::cgalMesh("sphere");
  CutInput input;
  input.landmarks.push_back(atVertex(mesh, 70));
  input.names.push_back("north");
  try
  {
    cutAlongPaths(mesh, input, {}, "sphere");
    FAIL() << "a sphere was accepted as a disk";
  }
  catch (const Error& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("'north'"), std::string::npos) << message;
    EXPECT_NE(message.find("0 boundary loops"), std::string::npos) << message;
  }
}

TEST(PathCutter, CrossingPathsAreNamed)
{
  // An equator and a meridian loop with no common landmark must cross.
  const auto mesh = dt::cgalMesh("sphere");
  const auto input =
    vertexLandmarks(mesh, {8, 11, 117, 0, 138, 70, 46}, {{0, 1, 2, 3, 4}, {5, 1, 6, 3}});
  // Meeting the equator at its landmarks e1 and e3 is legal; a loop over the
  // poles through two other points must cross it.
  EXPECT_NO_THROW(cutAlongPaths(mesh, input, {}, "sphere"));
  const auto crossing =
    vertexLandmarks(mesh, {8, 11, 117, 0, 138, 70, 46, 154, 104}, {{0, 1, 2, 3, 4}, {5, 7, 6, 8}});
  try
  {
    cutAlongPaths(mesh, crossing, {}, "sphere");
    FAIL() << "crossing paths were accepted";
  }
  catch (const Error& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("closed path 0"), std::string::npos) << message;
    EXPECT_NE(message.find("closed path 1"), std::string::npos) << message;
  }
}

TEST(PathCutter, LandmarksOnDifferentComponentsCannotBeJoined)
{
  auto one = dt::cgalMesh("sphere");
  TriangleMesh two;
  two.points.resize(2 * one.vertexCount(), 3);
  two.points << one.points, (one.points.rowwise() + Eigen::RowVector3d(3.0, 0.0, 0.0));
  two.triangles.resize(2 * one.triangleCount(), 3);
  two.triangles << one.triangles, (one.triangles.array() + one.vertexCount()).matrix();
  const auto input = vertexLandmarks(two, {8, 11, 117 + one.vertexCount()}, {{0, 1, 2}});
  try
  {
    cutAlongPaths(two, input, {}, "spheres");
    FAIL() << "a path between components was accepted";
  }
  catch (const Error& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("no geodesic"), std::string::npos) << message;
    EXPECT_NE(message.find("'L1'"), std::string::npos) << message;
  }
}

TEST(PathCutter, RealMeshCutMatchesOnBothSides)
{
  // Cow and bull cut with corresponding landmarks: the parts pair up.
  for (const char* name : {"cow", "bull"})
  {
    const auto mesh = dt::cgalMesh(name);
    const auto file = readLandmarks(dt::testingDataPath("cow_bull.landmarks.json"));
    const auto side = std::string(name) == "cow" ? Side::Source : Side::Target;
    const auto cut = cutAlongPaths(mesh, makeCutInput(file, side, mesh, name), {}, name);
    expectConsistentCut(mesh, cut);
    EXPECT_EQ(cut.parts.size(), file.closedPaths.size() + 1) << name;
    for (const auto& part : cut.parts)
    {
      EXPECT_TRUE(part.isDisk()) << name;
    }
  }
}

TEST(PathCutter, GenusTwoEightCutByFourPatchBoundariesGivesFourDisks)
{
  // CGAL's `eight`: the rims of its outline and of both holes, joined by
  // bridges over the front and the back, bound four patches.
  const auto mesh = dt::cgalMesh("eight");
  const auto file = readLandmarks(dt::testingDataPath("eight.landmarks.json"));
  const auto cut =
    cutAlongPaths(mesh, makeCutInput(file, Side::Source, mesh, "eight"), {}, "eight");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 4u);
  for (const auto& part : cut.parts)
  {
    EXPECT_TRUE(part.isDisk()) << part.eulerCharacteristic << " " << part.boundaryLoops;
    EXPECT_EQ(part.landmarks.size(), 14u);
  }
}

TEST(PathCutter, PathOutToAFingertipAndBackKeepsItsSidesApart)
{
  // From two points at the base of a bent finger out to a landmark on the
  // outside of its tip and back: both geodesics hug the inside of the bend
  // and wrap over the end of the finger together, so that they touch. The
  // cut routes one of them round the other, a triangle apart.
  const auto mesh = bentFinger(24, 60);
  const std::vector<int> vertices{nearestVertex(mesh, {1.232, 0.0, 1.259}),
    nearestVertex(mesh, {0.75, -0.15, 0.62}), nearestVertex(mesh, {0.75, 0.15, 0.62})};
  const auto input = vertexLandmarks(mesh, vertices, {{1, 0, 2}});
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    CutOptions options;
    options.method = method;
    const auto cut = cutAlongPaths(mesh, input, options, "finger");
    expectConsistentCut(mesh, cut);
    ASSERT_EQ(cut.parts.size(), 2u);
    for (const auto& part : cut.parts)
    {
      EXPECT_TRUE(part.isDisk()) << part.eulerCharacteristic << " " << part.boundaryLoops;
    }
    // The geodesics met: one segment was rerouted, and the cut says so.
    ASSERT_EQ(cut.warnings.size(), 1u);
    EXPECT_NE(cut.warnings.front().find("was routed round"), std::string::npos)
      << cut.warnings.front();
    const auto& out = segmentBetween(cut, 1, 0);
    const auto& back = segmentBetween(cut, 0, 2);
    EXPECT_EQ(trianglesJoining(cut, out, back), 0);
    // Neither is absurd: each within 5% of its own geodesic.
    for (const auto* segment : {&out, &back})
    {
      const double geodesic =
        finder.find(vertices[segment->from], vertices[segment->to], method).length;
      EXPECT_LE(segment->length, 1.05 * geodesic);
      EXPECT_GE(segment->length, geodesic * (1.0 - 1e-9));
    }
  }
}

TEST(PathCutter, LoopThroughTheFourHoovesCutsCowAndBullAlike)
{
  // A loop through the hooves goes down and up each leg; on both meshes
  // some of the geodesics down a leg and up it again touch. Rerouted, they
  // keep apart, and the parts pair up.
  const auto file = readLandmarks(dt::testingDataPath("cow_bull_hooves.landmarks.json"));
  const std::multiset<std::vector<int>> expected{{0, 1, 2, 3}, {0, 1, 2, 3, 4, 5}};
  for (const auto side : {Side::Source, Side::Target})
  {
    const std::string name = side == Side::Source ? "cow" : "bull";
    SCOPED_TRACE(name);
    const auto mesh = dt::cgalMesh(name);
    const auto cut = cutAlongPaths(mesh, makeCutInput(file, side, mesh, name), {}, name);
    expectConsistentCut(mesh, cut);
    EXPECT_EQ(partLandmarks(cut), expected);
    for (const auto& part : cut.parts)
    {
      EXPECT_TRUE(part.isDisk());
    }
    expectReroutedApart(mesh, cut, file, 1.2);
  }
}

/// The landmarks round the boundary of the part that holds `landmark`, in
/// loop order.
std::vector<int> boundaryLandmarksOfPart(const CutResult& cut, int landmark)
{
  int part = -1;
  for (int f = 0; f < cut.mesh.triangleCount() && part < 0; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      part =
        cut.landmarkOfPoint[cut.mesh.triangles(f, k)] == landmark ? cut.partOfTriangle[f] : part;
    }
  }
  std::vector<int> rows;
  for (int f = 0; f < cut.mesh.triangleCount(); ++f)
  {
    if (cut.partOfTriangle[f] == part)
    {
      rows.push_back(f);
    }
  }
  const PartIndex index = indexPart(cut.mesh.triangles, cut.mesh.vertexCount(), rows);
  const HalfedgeTopology topology(index.triangles, static_cast<int>(index.globalPoint.size()));
  int start = -1;
  for (int h = 0; h < topology.halfedgeCount() && start < 0; ++h)
  {
    start = topology.isBoundary(h) ? h : -1;
  }
  std::vector<int> landmarks;
  int h = start;
  do
  {
    const int l = cut.landmarkOfPoint[index.globalPoint[topology.tail(h)]];
    if (l >= 0)
    {
      landmarks.push_back(l);
    }
    h = topology.outgoing(topology.head(h));
  } while (h != start);
  return landmarks;
}

TEST(PathCutter, AnOpenPathToTheTailOpensItsPartWithoutDividingIt)
{
  // The hooves on the loop, the tail inside: a slit from a hind hoof to the
  // tail's tip. The part stays one disk, its boundary running up one side of
  // the slit and back down the other: the hoof twice, the tip once.
  auto file = readLandmarks(dt::testingDataPath("cow_bull_hooves.landmarks.json"));
  const int hoof = file.indexOf("hind_b");
  const int tail = file.indexOf("tail");
  file.openPaths = {{hoof, tail}};
  for (const auto side : {Side::Source, Side::Target})
  {
    const std::string name = side == Side::Source ? "cow" : "bull";
    SCOPED_TRACE(name);
    const auto mesh = dt::cgalMesh(name);
    const auto cut = cutAlongPaths(mesh, makeCutInput(file, side, mesh, name), {}, name);
    expectConsistentCut(mesh, cut);
    ASSERT_EQ(cut.parts.size(), 2u);
    for (const auto& part : cut.parts)
    {
      EXPECT_TRUE(part.isDisk());
    }
    ASSERT_EQ(cut.segments.back().openPath, 0);
    const auto around = boundaryLandmarksOfPart(cut, tail);
    EXPECT_EQ(std::count(around.begin(), around.end(), tail), 1);
    EXPECT_EQ(std::count(around.begin(), around.end(), hoof), 2);
    // Up the slit and straight back down it.
    const auto at = std::find(around.begin(), around.end(), tail) - around.begin();
    const auto n = static_cast<long>(around.size());
    EXPECT_EQ(around[(at + 1) % n], hoof);
    EXPECT_EQ(around[(at + n - 1) % n], hoof);
  }
}

TEST(PathCutter, ShortSlitsAndSlitsToTipsCloseTogetherKeepTheirPartOneDisk)
{
  // A sphere cut round its equator, three slits into the north: a short
  // one, two rings long, and two whose tips are two columns apart.
  const int around = 32;
  const int rings = 24;
  const auto mesh = dt::latitudeLongitudeSphere(around, rings,
    [](double theta, double phi)
    {
      return Eigen::RowVector3d(
        std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    });
  const auto at = [&](int ring, int i) { return 2 + (ring - 1) * around + i; };
  auto input = vertexLandmarks(mesh,
    {at(12, 0), at(12, 8), at(12, 16), at(12, 24), at(10, 0), at(6, 11), at(6, 13)},
    {{0, 1, 2, 3}});
  input.openPaths = {{0, 4}, {1, 5}, {2, 6}};
  const auto cut = cutAlongPaths(mesh, input, {}, "sphere");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 2u);
  for (const auto& part : cut.parts)
  {
    EXPECT_TRUE(part.isDisk());
  }
  const auto around4 = boundaryLandmarksOfPart(cut, 4);
  for (const int tip : {4, 5, 6})
  {
    EXPECT_EQ(std::count(around4.begin(), around4.end(), tip), 1) << tip;
  }
  for (const int start : {0, 1, 2})
  {
    EXPECT_EQ(std::count(around4.begin(), around4.end(), start), 2) << start;
  }
  EXPECT_EQ(std::count(around4.begin(), around4.end(), 3), 1);
  // The southern part is untouched by the slits.
  EXPECT_EQ(boundaryLandmarksOfPart(cut, 3).size() + 6, around4.size());
}

TEST(PathCutter, ASlitStartingOffTheCutsIsAnError)
{
  // A slit must hang off a closed path: one between two interior landmarks
  // would cut a hole, and the cutter names it before any work.
  const auto mesh = dt::cgalMesh("cow");
  auto file = readLandmarks(dt::testingDataPath("cow_bull_hooves.landmarks.json"));
  const auto input0 = makeCutInput(file, Side::Source, mesh, "cow");
  CutInput input = input0;
  input.openPaths = {{file.indexOf("muzzle"), file.indexOf("tail")}};
  try
  {
    cutAlongPaths(mesh, input, {}, "cow");
    FAIL() << "a slit between two interior landmarks was cut";
  }
  catch (const Error& error)
  {
    const std::string message = error.what();
    EXPECT_NE(message.find("open path 0"), std::string::npos) << message;
    EXPECT_NE(message.find("muzzle"), std::string::npos) << message;
  }
}

TEST(PathCutter, PathThroughAFingertipOfCGALManIsRoutedApart)
{
  // Head, back of the right wrist, a fingertip, the thumb side of the wrist:
  // the geodesics out to the fingertip and back touch on the finger, and
  // those from the wrist up the arm to the head touch on the arm.
  const auto mesh = dt::cgalMesh("man");
  const auto file = readLandmarks(dt::testingDataPath("man_fingertip.landmarks.json"));
  const auto cut = cutAlongPaths(mesh, makeCutInput(file, Side::Source, mesh, "man"), {}, "man");
  expectConsistentCut(mesh, cut);
  ASSERT_EQ(cut.parts.size(), 2u);
  for (const auto& part : cut.parts)
  {
    EXPECT_TRUE(part.isDisk());
  }
  EXPECT_EQ(reroutedSegments(cut, file).size(), 2u);
  expectReroutedApart(mesh, cut, file, 1.1);
}

TEST(PathCutter, ThreePathsOutToOneFingertipKeepTheirOrderThere)
{
  // Two loops out to the fingertip from the base, sharing the segment from
  // L1: the three segments at the tip run up the finger together, and the
  // rerouted ones must leave the tip in the order of their ends at the base
  // (L1, L2, L3 round the finger), so that the loop through L2 (nearer the
  // finger) lies inside the loop through L3.
  const auto mesh = bentFinger(24, 60);
  const std::vector<int> vertices{nearestVertex(mesh, {1.232, 0.0, 1.259}),
    nearestVertex(mesh, {0.75, -0.15, 0.62}), nearestVertex(mesh, {0.45, 0.05, 0.88}),
    nearestVertex(mesh, {0.75, 0.3, 0.62})};
  const auto input = vertexLandmarks(mesh, vertices, {{1, 0, 2}, {1, 0, 3}});
  const auto cut = cutAlongPaths(mesh, input, {}, "finger");
  expectConsistentCut(mesh, cut);
  for (const auto& part : cut.parts)
  {
    EXPECT_TRUE(part.isDisk()) << part.eulerCharacteristic << " " << part.boundaryLoops;
  }
  const std::multiset<std::vector<int>> expected{{0, 1, 2}, {0, 1, 2, 3}, {0, 1, 3}};
  EXPECT_EQ(partLandmarks(cut), expected);
  EXPECT_FALSE(cut.warnings.empty());
}
