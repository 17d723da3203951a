// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/HalfedgeTopology.h"
#include "densecorr/Landmarks.h"
#include "densecorr/PathCutter.h"

#include <gtest/gtest.h>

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
