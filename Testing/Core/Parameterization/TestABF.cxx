// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/ABF.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Distortion.h"
#include "densecorr/HalfedgeTopology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>

namespace
{
constexpr double pi = 3.14159265358979323846;

/// An n by m grid of squares, two triangles each, on the surface point(s, t)
/// for s, t in [0, 1].
densecorr::TriangleMesh gridSurface(
  int n, int m, const std::function<Eigen::RowVector3d(double, double)>& point)
{
  densecorr::TriangleMesh mesh;
  mesh.points.resize((n + 1) * (m + 1), 3);
  for (int j = 0; j <= m; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      mesh.points.row(j * (n + 1) + i) = point(double(i) / n, double(j) / m);
    }
  }
  mesh.triangles.resize(2 * n * m, 3);
  for (int j = 0, f = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int v = j * (n + 1) + i;
      // Alternate the diagonals so that no direction is favoured.
      if ((i + j) % 2 == 0)
      {
        mesh.triangles.row(f++) << v, v + 1, v + n + 2;
        mesh.triangles.row(f++) << v, v + n + 2, v + n + 1;
      }
      else
      {
        mesh.triangles.row(f++) << v, v + 1, v + n + 1;
        mesh.triangles.row(f++) << v + 1, v + n + 2, v + n + 1;
      }
    }
  }
  return mesh;
}

/// Grows a topological disk of about `faceCount` triangles around vertex
/// `seed`, in breadth-first order, adding a triangle only when it touches the
/// region along one edge with its third vertex outside, or along two edges:
/// then the region stays a disk.
densecorr::TriangleMesh geodesicDisk(const densecorr::TriangleMesh& mesh, int seed, int faceCount)
{
  const densecorr::HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  std::vector<char> inside(mesh.triangleCount(), 0);
  std::vector<int> vertexUses(mesh.vertexCount(), 0);
  std::vector<int> region;
  const auto add = [&](int f) {
    inside[f] = 1;
    region.push_back(f);
    for (int k = 0; k < 3; ++k)
    {
      ++vertexUses[mesh.triangles(f, k)];
    }
  };
  add(densecorr::HalfedgeTopology::face(topology.outgoing(seed)));
  std::deque<int> queue;
  std::size_t visited = 0;
  while (static_cast<int>(region.size()) < faceCount && visited < region.size())
  {
    const int f = region[visited++];
    for (int k = 0; k < 3; ++k)
    {
      const int twin = topology.opposite(densecorr::HalfedgeTopology::halfedge(f, k));
      if (twin >= 0)
      {
        queue.push_back(densecorr::HalfedgeTopology::face(twin));
      }
    }
    for (std::size_t tries = queue.size(); tries > 0 && !queue.empty(); --tries)
    {
      const int g = queue.front();
      queue.pop_front();
      if (inside[g])
      {
        continue;
      }
      int sharedEdges = 0;
      int newVertices = 0;
      for (int k = 0; k < 3; ++k)
      {
        const int twin = topology.opposite(densecorr::HalfedgeTopology::halfedge(g, k));
        sharedEdges += twin >= 0 && inside[densecorr::HalfedgeTopology::face(twin)];
        newVertices += vertexUses[mesh.triangles(g, k)] == 0;
      }
      if ((sharedEdges == 1 && newVertices == 1) || sharedEdges == 2)
      {
        add(g);
      }
      else
      {
        queue.push_back(g);
      }
    }
  }
  std::vector<int> newIndex(mesh.vertexCount(), -1);
  densecorr::TriangleMesh disk;
  disk.triangles.resize(static_cast<Eigen::Index>(region.size()), 3);
  std::vector<int> oldIndex;
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& index = newIndex[mesh.triangles(region[r], k)];
      if (index < 0)
      {
        index = static_cast<int>(oldIndex.size());
        oldIndex.push_back(mesh.triangles(region[r], k));
      }
      disk.triangles(static_cast<Eigen::Index>(r), k) = index;
    }
  }
  disk.points.resize(static_cast<Eigen::Index>(oldIndex.size()), 3);
  for (std::size_t v = 0; v < oldIndex.size(); ++v)
  {
    disk.points.row(static_cast<Eigen::Index>(v)) = mesh.points.row(oldIndex[v]);
  }
  return disk;
}

void expectIsometric(const densecorr::TriangleMesh& mesh)
{
  const auto result = densecorr::flattenABF(mesh.points, mesh.triangles);
  ASSERT_EQ(result.method, densecorr::FlattenMethod::ABF) << result.note;
  EXPECT_TRUE(result.converged);
  const Eigen::VectorXd angles3d = densecorr::cornerAngles(mesh.points, mesh.triangles);
  EXPECT_LT((result.angles - angles3d).cwiseAbs().maxCoeff(), 1e-9);
  const auto d = densecorr::measureDistortion(mesh.points, mesh.triangles, result.uv);
  EXPECT_NEAR(d.stretchL2, 1.0, 1e-6);
  EXPECT_NEAR(d.stretchLinf, 1.0, 1e-6);
  EXPECT_LT(d.angleErrorMax, 1e-6);
  EXPECT_NEAR(d.uvScale, 1.0, 1e-9);
  EXPECT_EQ(d.flippedCount, 0);
}

struct Comparison
{
  densecorr::FlattenResult abf;
  densecorr::Distortion abfDistortion;
  densecorr::Distortion lscmDistortion;
};

Comparison compareWithLSCM(const densecorr::TriangleMesh& part)
{
  Comparison c;
  c.abf = densecorr::flattenABF(part.points, part.triangles);
  c.abfDistortion = densecorr::measureDistortion(part.points, part.triangles, c.abf.uv);
  c.lscmDistortion = densecorr::measureDistortion(
    part.points, part.triangles, densecorr::flattenLSCM(part.points, part.triangles));
  return c;
}

void expectBetterAnglesThanLSCM(const densecorr::TriangleMesh& part, const std::string& name)
{
  ASSERT_NO_THROW(densecorr::diskBoundaryLoop(part.triangles, part.vertexCount())) << name;
  const Comparison c = compareWithLSCM(part);
  ASSERT_EQ(c.abf.method, densecorr::FlattenMethod::ABF) << name << ": " << c.abf.note;
  EXPECT_TRUE(c.abf.converged) << name;
  EXPECT_EQ(c.abfDistortion.flippedCount, 0) << name;
  EXPECT_EQ(c.abfDistortion.degenerateCount, 0) << name;
  EXPECT_LT(c.abfDistortion.angleErrorMean, c.lscmDistortion.angleErrorMean) << name;
  std::cout << name << ": " << part.triangleCount() << " faces, " << c.abf.iterations
            << " iterations, angle error ABF++ " << c.abfDistortion.angleErrorMean << " (max "
            << c.abfDistortion.angleErrorMax << "), LSCM " << c.lscmDistortion.angleErrorMean
            << " (max " << c.lscmDistortion.angleErrorMax << "); stretch L2 ABF++ "
            << c.abfDistortion.stretchL2 << ", LSCM " << c.lscmDistortion.stretchL2 << "\n";
}
} // namespace

TEST(ABF, CylinderPatchFlattensIsometrically)
{
  expectIsometric(gridSurface(24, 16, [](double s, double t) {
    const double angle = 2.0 * s;
    return Eigen::RowVector3d(std::cos(angle), std::sin(angle), 1.5 * t);
  }));
}

TEST(ABF, ConePatchFlattensIsometrically)
{
  // Half-angle 30 degrees, away from the apex.
  expectIsometric(gridSurface(20, 12, [](double s, double t) {
    const double r = 0.5 + t;
    const double angle = 3.0 * s;
    return Eigen::RowVector3d(r * 0.5 * std::cos(angle), r * 0.5 * std::sin(angle), r * std::sqrt(0.75));
  }));
}

TEST(ABF, CurvedPartsHaveLessAngleDistortionThanLSCM)
{
  expectBetterAnglesThanLSCM(densecorr::testing::cgalMesh("nefertiti"), "nefertiti");
  expectBetterAnglesThanLSCM(geodesicDisk(densecorr::testing::cgalMesh("bull"), 5000, 3000), "bull disk");
  expectBetterAnglesThanLSCM(geodesicDisk(densecorr::testing::cgalMesh("cow"), 100, 2000), "cow disk");
  expectBetterAnglesThanLSCM(geodesicDisk(densecorr::testing::cgalMesh("hand"), 500, 1500), "hand disk");
  expectBetterAnglesThanLSCM(
    geodesicDisk(densecorr::testing::cgalMesh("mannequin-devil"), 5000, 5000), "mannequin disk");
}
