// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/HalfedgeTopology.h"
#include "densecorr/MeshValidation.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

using densecorr::MeshReport;
using densecorr::TriangleMesh;

namespace
{
TriangleMesh makeMesh(
  const std::vector<Eigen::RowVector3d>& points, const std::vector<Eigen::RowVector3i>& triangles)
{
  TriangleMesh mesh;
  mesh.points.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    mesh.points.row(static_cast<Eigen::Index>(i)) = points[i];
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t];
  }
  return mesh;
}

/// A consistently oriented tetrahedron, shifted by `offset` points and by x.
void addTetrahedron(std::vector<Eigen::RowVector3d>& points,
  std::vector<Eigen::RowVector3i>& triangles, double x = 0.0)
{
  const int o = static_cast<int>(points.size());
  points.insert(points.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}, {x, 0, 1}});
  triangles.insert(triangles.end(),
    {{o, o + 2, o + 1}, {o, o + 1, o + 3}, {o, o + 3, o + 2}, {o + 1, o + 2, o + 3}});
}

TriangleMesh tetrahedron()
{
  std::vector<Eigen::RowVector3d> points;
  std::vector<Eigen::RowVector3i> triangles;
  addTetrahedron(points, triangles);
  return makeMesh(points, triangles);
}

/// An n by m grid wrapped into a torus: genus 1, 2 n m triangles.
TriangleMesh torus(int n, int m)
{
  TriangleMesh mesh;
  mesh.points.resize(n * m, 3);
  mesh.triangles.resize(2 * n * m, 3);
  const double pi = std::acos(-1.0);
  const auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      mesh.points.row(id(i, j)) << (2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u),
        std::sin(v);
      mesh.triangles.row(2 * id(i, j)) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      mesh.triangles.row(2 * id(i, j) + 1) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
    }
  }
  return mesh;
}

/// The triangles of mesh whose centroid satisfies keep(centroid).
template <typename Keep>
TriangleMesh keepTriangles(const TriangleMesh& mesh, Keep keep)
{
  std::vector<int> kept;
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centroid += mesh.points.row(mesh.triangles(t, k)) / 3.0;
    }
    if (keep(centroid))
    {
      kept.push_back(t);
    }
  }
  TriangleMesh result{mesh.points, densecorr::Triangles(static_cast<Eigen::Index>(kept.size()), 3)};
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    result.triangles.row(static_cast<Eigen::Index>(i)) = mesh.triangles.row(kept[i]);
  }
  return result;
}

int problems(const MeshReport& r)
{
  return r.nonFinitePoints + r.outOfRangeTriangles + r.repeatedCornerTriangles +
    r.degenerateTriangles + r.duplicateTriangles + r.nonManifoldEdges + r.misorientedEdges +
    r.nonManifoldVertices;
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}
} // namespace

TEST(MeshValidation, ClosedCGALMeshesHaveTheirGenus)
{
  struct Expected
  {
    const char* name;
    int genus;
  };
  for (const Expected& e : {Expected{"bull", 0}, Expected{"sphere", 0}, Expected{"knot1", 1},
         Expected{"eight", 2}, Expected{"3torus", 3}})
  {
    const auto mesh = densecorr::testing::cgalMesh(e.name);
    const MeshReport report = densecorr::validateMesh(mesh);
    EXPECT_TRUE(report.usable()) << e.name << "\n" << report.summary();
    EXPECT_EQ(problems(report), 0) << e.name;
    EXPECT_EQ(report.unreferencedPoints, 0) << e.name;
    EXPECT_EQ(report.points, mesh.vertexCount());
    EXPECT_EQ(report.triangles, mesh.triangleCount());
    EXPECT_EQ(report.components, 1) << e.name;
    EXPECT_EQ(report.boundaryLoops, 0) << e.name;
    EXPECT_EQ(report.genus, e.genus) << e.name;
    EXPECT_EQ(report.eulerCharacteristic, 2 - 2 * e.genus) << e.name;
  }
}

TEST(MeshValidation, BoundaryLoopsOfCGALMeshes)
{
  const MeshReport nefertiti = densecorr::validateMesh(densecorr::testing::cgalMesh("nefertiti"));
  EXPECT_TRUE(nefertiti.usable());
  EXPECT_EQ(nefertiti.boundaryLoops, 1);
  EXPECT_EQ(nefertiti.eulerCharacteristic, 1);
  EXPECT_EQ(nefertiti.genus, 0);
  const MeshReport holes =
    densecorr::validateMesh(densecorr::testing::cgalMesh("double-torus-3-holes"));
  EXPECT_TRUE(holes.usable());
  EXPECT_EQ(holes.boundaryLoops, 3);
  EXPECT_EQ(holes.genus, 2);
  const MeshReport blobs = densecorr::validateMesh(densecorr::testing::cgalMesh("blobby_3cc"));
  EXPECT_TRUE(blobs.usable());
  EXPECT_EQ(blobs.components, 3);
  EXPECT_TRUE(contains(blobs.summary(), "warning: 3 connected components")) << blobs.summary();
}

TEST(MeshValidation, CutSpheresAreDisksAndAnnuli)
{
  const auto sphere = densecorr::testing::cgalMesh("sphere");
  const double top = sphere.points.col(2).maxCoeff();
  const MeshReport cap =
    densecorr::validateMesh(keepTriangles(sphere, [&](const auto& c) { return c[2] < 0.3 * top; }));
  EXPECT_TRUE(cap.usable()) << cap.summary();
  EXPECT_EQ(cap.boundaryLoops, 1);
  EXPECT_EQ(cap.eulerCharacteristic, 1);
  EXPECT_EQ(cap.genus, 0);
  // The removed triangles leave points behind: a warning, not an error.
  EXPECT_GT(cap.unreferencedPoints, 0);
  EXPECT_TRUE(contains(cap.summary(), "warning: unreferenced points: ")) << cap.summary();
  const MeshReport band = densecorr::validateMesh(
    keepTriangles(sphere, [&](const auto& c) { return std::abs(c[2]) < 0.3 * top; }));
  EXPECT_TRUE(band.usable());
  EXPECT_EQ(band.boundaryLoops, 2);
  EXPECT_EQ(band.eulerCharacteristic, 0);
  EXPECT_EQ(band.genus, 0);
}

TEST(MeshValidation, DefectsOfCGALMeshes)
{
  const MeshReport sliding =
    densecorr::validateMesh(densecorr::testing::cgalMesh("degtri_sliding"));
  EXPECT_TRUE(sliding.usable()); // four flat triangles: a warning
  EXPECT_EQ(sliding.degenerateTriangles, 4);
  const MeshReport shuffled =
    densecorr::validateMesh(densecorr::testing::cgalMesh("cube-shuffled"));
  EXPECT_FALSE(shuffled.usable());
  EXPECT_GT(shuffled.misorientedEdges, 0);
  EXPECT_EQ(shuffled.nonManifoldEdges, 0);
  EXPECT_EQ(shuffled.genus, -1);
  const MeshReport polygons = densecorr::validateMesh(densecorr::testing::cgalMesh("polygon_mesh"));
  EXPECT_FALSE(polygons.usable());
  EXPECT_EQ(polygons.nonManifoldVertices, 2);
  EXPECT_EQ(polygons.nonManifoldEdges, 0);
}

TEST(MeshValidation, AgreesWithHalfedgeTopologyOnEveryCGALMesh)
{
  int checked = 0;
  const std::filesystem::path folder = densecorr::testing::environmentPath("DENSECORR_CGAL_MESHES");
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    if (entry.path().extension() != ".off")
    {
      continue;
    }
    TriangleMesh mesh;
    try
    {
      mesh = densecorr::readOFF(entry.path().string());
    }
    catch (const densecorr::Error&)
    {
      continue; // COFF and other variants the reader does not take
    }
    const MeshReport report = densecorr::validateMesh(mesh);
    const std::string name = entry.path().filename().string();
    const bool edgesOk = report.nonManifoldEdges == 0 && report.misorientedEdges == 0;
    std::unique_ptr<densecorr::HalfedgeTopology> topology;
    try
    {
      topology = std::make_unique<densecorr::HalfedgeTopology>(mesh.triangles, mesh.vertexCount());
    }
    catch (const densecorr::Error&)
    {
    }
    ASSERT_EQ(edgesOk, topology != nullptr) << name << "\n" << report.summary();
    ++checked;
    if (!topology || report.repeatedCornerTriangles + report.degenerateTriangles > 0)
    {
      continue;
    }
    std::vector<int> trianglesAt(mesh.vertexCount(), 0);
    for (int t = 0; t < mesh.triangleCount(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++trianglesAt[mesh.triangles(t, k)];
      }
    }
    int splitFans = 0;
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      splitFans += topology->fanSize(v) < trianglesAt[v];
    }
    EXPECT_EQ(report.nonManifoldVertices, splitFans) << name;
  }
  EXPECT_GT(checked, 100);
}

TEST(MeshValidation, DegenerateTriangles)
{
  // Collinear corners, a repeated corner, and a sliver far below rounding
  // noise at the mesh's scale; a thin but real sliver is fine. Only the
  // repeated corner makes the mesh unusable: the flat ones are warnings.
  const TriangleMesh mesh =
    makeMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0.5, 1e-15, 0}, {0.5, 1e-5, 0}, {0, 2, 0}},
      {{0, 1, 2}, {0, 0, 5}, {0, 1, 3}, {0, 1, 4}, {0, 2, 5}});
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.repeatedCornerTriangles, 1);
  EXPECT_EQ(report.examples.repeatedCornerTriangles, (std::vector<int>{1}));
  EXPECT_EQ(report.degenerateTriangles, 2);
  EXPECT_EQ(report.examples.degenerateTriangles, (std::vector<int>{0, 2}));
  EXPECT_FALSE(report.usable());
  EXPECT_EQ(report.genus, -1);
  EXPECT_TRUE(contains(report.errors(), "triangles with a repeated corner: 1 (first: 1)"))
    << report.errors();
  EXPECT_FALSE(contains(report.errors(), "degenerate")) << report.errors();
  EXPECT_TRUE(contains(report.summary(), "warning: degenerate triangles: 2 (first: 0, 2)"))
    << report.summary();

  // Without the repeated corner the flat triangles alone are allowed.
  const TriangleMesh flat =
    makeMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 2, 0}}, {{0, 1, 2}, {0, 2, 3}});
  EXPECT_TRUE(densecorr::validateMesh(flat).usable());

  // A mesh of nothing but flat triangles has no surface: an error.
  const TriangleMesh line =
    makeMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {{0, 1, 2}, {1, 3, 2}});
  const MeshReport lineReport = densecorr::validateMesh(line);
  EXPECT_FALSE(lineReport.usable());
  EXPECT_TRUE(contains(lineReport.errors(), "every triangle has zero area")) << lineReport.errors();
}

TEST(MeshValidation, DuplicateTriangles)
{
  TriangleMesh mesh = tetrahedron();
  mesh.triangles.conservativeResize(6, 3);
  mesh.triangles.row(4) << 1, 2, 0; // triangle 0 rotated
  mesh.triangles.row(5) << 3, 2, 1; // triangle 3 reversed
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.duplicateTriangles, 2);
  EXPECT_EQ(report.examples.duplicateTriangles, (std::vector<int>{4, 5}));
  EXPECT_FALSE(report.usable());
}

TEST(MeshValidation, NonManifoldEdge)
{
  // Three triangles on the edge (0, 1).
  const TriangleMesh fin = makeMesh(
    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshReport report = densecorr::validateMesh(fin);
  EXPECT_EQ(report.nonManifoldEdges, 1);
  EXPECT_EQ(report.examples.nonManifoldEdges, (std::vector<std::array<int, 2>>{{0, 1}}));
  EXPECT_EQ(report.misorientedEdges, 0);
  // The edge's ends have no single fan either.
  EXPECT_EQ(report.examples.nonManifoldVertices, (std::vector<int>{0, 1}));
  EXPECT_FALSE(report.usable());
  try
  {
    densecorr::requireUsableMesh(fin, "fin.off");
    FAIL();
  }
  catch (const densecorr::Error& error)
  {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind("fin.off: the mesh cannot be used:\n", 0), 0u) << message;
    EXPECT_TRUE(contains(message, "\n  non-manifold edges: 1 (first: (0, 1))")) << message;
  }
}

TEST(MeshValidation, BowtieIsANonManifoldVertex)
{
  const TriangleMesh bowtie =
    makeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
  const MeshReport report = densecorr::validateMesh(bowtie);
  EXPECT_EQ(report.nonManifoldVertices, 1);
  EXPECT_EQ(report.examples.nonManifoldVertices, (std::vector<int>{0}));
  EXPECT_EQ(report.nonManifoldEdges, 0);
  EXPECT_EQ(report.components, 1);
  EXPECT_EQ(report.genus, -1);
  EXPECT_FALSE(report.usable());
  EXPECT_THROW(densecorr::requireUsableMesh(bowtie, "bowtie"), densecorr::Error);
}

TEST(MeshValidation, MisorientedEdge)
{
  const TriangleMesh mesh =
    makeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 1, 3}});
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.misorientedEdges, 1);
  EXPECT_EQ(report.examples.misorientedEdges, (std::vector<std::array<int, 2>>{{0, 1}}));
  EXPECT_EQ(report.nonManifoldVertices, 0);
  EXPECT_FALSE(report.usable());
}

TEST(MeshValidation, UnreferencedPointsAreAWarning)
{
  TriangleMesh mesh = tetrahedron();
  mesh.points.conservativeResize(5, 3);
  mesh.points.row(4) << 9, 9, 9;
  const MeshReport report = densecorr::requireUsableMesh(mesh, "extra.off");
  EXPECT_EQ(report.unreferencedPoints, 1);
  EXPECT_EQ(report.examples.unreferencedPoints, (std::vector<int>{4}));
  EXPECT_EQ(report.components, 1);
  EXPECT_EQ(report.genus, 0);
  EXPECT_TRUE(report.errors().empty());
  EXPECT_TRUE(contains(report.summary(), "warning: unreferenced points: 1 (first: 4)"))
    << report.summary();
}

TEST(MeshValidation, NonFinitePoints)
{
  TriangleMesh mesh = tetrahedron();
  mesh.points(3, 1) = std::numeric_limits<double>::quiet_NaN();
  mesh.points(1, 0) = std::numeric_limits<double>::infinity();
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.nonFinitePoints, 2);
  EXPECT_EQ(report.examples.nonFinitePoints, (std::vector<int>{1, 3}));
  EXPECT_FALSE(report.usable());
  // The topology is still examined.
  EXPECT_EQ(report.genus, 0);
}

TEST(MeshValidation, OutOfRangeCornersAreReportedNotFollowed)
{
  TriangleMesh mesh = tetrahedron();
  mesh.triangles.conservativeResize(6, 3);
  mesh.triangles.row(4) << 0, 1, 7;
  mesh.triangles.row(5) << -1, 2, 3;
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.outOfRangeTriangles, 2);
  EXPECT_EQ(report.examples.outOfRangeTriangles, (std::vector<int>{4, 5}));
  EXPECT_EQ(report.nonManifoldEdges, 0);
  EXPECT_EQ(report.eulerCharacteristic, 2);
  EXPECT_EQ(report.genus, -1);
  EXPECT_FALSE(report.usable());
}

TEST(MeshValidation, TwoComponentsAreAWarning)
{
  std::vector<Eigen::RowVector3d> points;
  std::vector<Eigen::RowVector3i> triangles;
  addTetrahedron(points, triangles);
  addTetrahedron(points, triangles, 5.0);
  const MeshReport report = densecorr::validateMesh(makeMesh(points, triangles));
  EXPECT_TRUE(report.usable());
  EXPECT_EQ(report.components, 2);
  EXPECT_EQ(report.eulerCharacteristic, 4);
  EXPECT_EQ(report.genus, 0);
  EXPECT_TRUE(contains(report.summary(), "warning: 2 connected components"));
}

TEST(MeshValidation, EmptyMeshes)
{
  const MeshReport empty = densecorr::validateMesh(TriangleMesh());
  EXPECT_FALSE(empty.usable());
  EXPECT_EQ(empty.errors(), "no triangles\n");
  EXPECT_EQ(empty.components, 0);
  TriangleMesh cloud;
  cloud.points = densecorr::Points::Random(3, 3);
  const MeshReport points = densecorr::validateMesh(cloud);
  EXPECT_FALSE(points.usable());
  EXPECT_EQ(points.unreferencedPoints, 3);
  try
  {
    densecorr::requireUsableMesh(cloud, "cloud.ply");
    FAIL();
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_EQ(std::string(error.what()), "cloud.ply: the mesh cannot be used:\n  no triangles");
  }
}

TEST(MeshValidation, ExamplesAreTheFirstFewOfMany)
{
  TriangleMesh mesh;
  mesh.points = densecorr::Points::Random(3, 3);
  mesh.triangles = densecorr::Triangles::Zero(12, 3);
  const MeshReport report = densecorr::validateMesh(mesh);
  EXPECT_EQ(report.repeatedCornerTriangles, 12);
  EXPECT_EQ(report.examples.repeatedCornerTriangles, (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(MeshValidation, AMillionTrianglesQuickly)
{
  const TriangleMesh mesh = torus(1000, 500);
  const auto start = std::chrono::steady_clock::now();
  const MeshReport report = densecorr::validateMesh(mesh);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "validateMesh: " << mesh.triangleCount() << " triangles in " << seconds << " s\n";
  RecordProperty("seconds", std::to_string(seconds));
  EXPECT_TRUE(report.usable()) << report.summary();
  EXPECT_EQ(report.genus, 1);
  EXPECT_EQ(report.eulerCharacteristic, 0);
  EXPECT_EQ(report.boundaryLoops, 0);
  EXPECT_EQ(report.components, 1);
}
