// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/ABF.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Distortion.h"
#include "densecorr/Geometry.h"
#include "densecorr/HalfedgeTopology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <functional>
#include <sstream>

namespace
{
using densecorr::pi;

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
  const auto add = [&](int f)
  {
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

/// A torus or a cylinder (wrapT false) of n by m squares, two triangles each.
densecorr::TriangleMesh wrappedGrid(int n, int m, bool wrapT)
{
  const int rows = wrapT ? m : m + 1;
  densecorr::TriangleMesh mesh;
  mesh.points.resize(n * rows, 3);
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double u = 2.0 * pi * i / n;
      const double v = wrapT ? 2.0 * pi * j / m : double(j) / m;
      mesh.points.row(j * n + i) = wrapT ? Eigen::RowVector3d((2.0 + std::cos(v)) * std::cos(u),
                                             (2.0 + std::cos(v)) * std::sin(u), std::sin(v))
                                         : Eigen::RowVector3d(std::cos(u), std::sin(u), v);
    }
  }
  mesh.triangles.resize(2 * n * m, 3);
  for (int j = 0, f = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int v00 = j * n + i;
      const int v10 = j * n + (i + 1) % n;
      const int v01 = ((j + 1) % rows) * n + i;
      const int v11 = ((j + 1) % rows) * n + (i + 1) % n;
      mesh.triangles.row(f++) << v00, v10, v11;
      mesh.triangles.row(f++) << v00, v11, v01;
    }
  }
  return mesh;
}

/// Splits the edge of face f that starts at its corner 0 at the fraction t
/// from its start. With sliver false both triangles of the edge are split,
/// making two needles when t is small; with sliver true only face f is, and
/// the zero-area triangle that a T-junction repair leaves closes the gap.
/// Returns false, changing nothing, for a boundary edge.
bool splitEdge(densecorr::TriangleMesh& mesh, int f, double t, bool sliver)
{
  const densecorr::HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const int h = densecorr::HalfedgeTopology::halfedge(f, 0);
  const int twin = topology.opposite(h);
  if (twin < 0)
  {
    return false;
  }
  const int a = topology.oppositeVertex(h);
  const int b = topology.tail(h);
  const int c = topology.head(h);
  const int m = mesh.vertexCount();
  mesh.points.conservativeResize(m + 1, 3);
  mesh.points.row(m) = mesh.points.row(b) + t * (mesh.points.row(c) - mesh.points.row(b));
  const int faceCount = mesh.triangleCount();
  mesh.triangles.conservativeResize(faceCount + 2, 3);
  mesh.triangles.row(f) << a, b, m;
  mesh.triangles.row(faceCount) << a, m, c;
  if (sliver)
  {
    mesh.triangles.row(faceCount + 1) << m, b, c;
  }
  else
  {
    const int d = topology.oppositeVertex(twin);
    mesh.triangles.row(densecorr::HalfedgeTopology::face(twin)) << c, m, d;
    mesh.triangles.row(faceCount + 1) << m, b, d;
  }
  return true;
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
/// A finger: the closed upper half of a long thin spheroid (semi-axes
/// radius, radius, length), open at its equator, `around` points a ring and
/// `rings` rings below the tip. A disk whose free boundary is the equator.
densecorr::TriangleMesh finger(double radius, double length, int around, int rings)
{
  densecorr::TriangleMesh mesh;
  mesh.points.resize(1 + around * rings, 3);
  mesh.points.row(0) << 0.0, 0.0, length;
  const auto vertex = [&](int ring, int i) { return 1 + (ring - 1) * around + i % around; };
  for (int ring = 1; ring <= rings; ++ring)
  {
    const double theta = 0.5 * pi * ring / rings;
    for (int i = 0; i < around; ++i)
    {
      const double phi = 2.0 * pi * i / around;
      mesh.points.row(vertex(ring, i)) << radius * std::sin(theta) * std::cos(phi),
        radius * std::sin(theta) * std::sin(phi), length * std::cos(theta);
    }
  }
  mesh.triangles.resize(around * (2 * rings - 1), 3);
  int f = 0;
  for (int i = 0; i < around; ++i)
  {
    mesh.triangles.row(f++) << 0, vertex(1, i), vertex(1, i + 1);
    for (int ring = 1; ring < rings; ++ring)
    {
      mesh.triangles.row(f++) << vertex(ring, i), vertex(ring + 1, i), vertex(ring + 1, i + 1);
      mesh.triangles.row(f++) << vertex(ring, i), vertex(ring + 1, i + 1), vertex(ring, i + 1);
    }
  }
  return mesh;
}
} // namespace

TEST(ABF, CylinderPatchFlattensIsometrically)
{
  expectIsometric(gridSurface(24, 16,
    [](double s, double t)
    {
      const double angle = 2.0 * s;
      return Eigen::RowVector3d(std::cos(angle), std::sin(angle), 1.5 * t);
    }));
}

TEST(ABF, ConePatchFlattensIsometrically)
{
  // Half-angle 30 degrees, away from the apex.
  expectIsometric(gridSurface(20, 12,
    [](double s, double t)
    {
      const double r = 0.5 + t;
      const double angle = 3.0 * s;
      return Eigen::RowVector3d(
        r * 0.5 * std::cos(angle), r * 0.5 * std::sin(angle), r * std::sqrt(0.75));
    }));
}

TEST(ABF, CurvedPartsHaveLessAngleDistortionThanLSCM)
{
  expectBetterAnglesThanLSCM(densecorr::testing::cgalMesh("nefertiti"), "nefertiti");
  expectBetterAnglesThanLSCM(
    geodesicDisk(densecorr::testing::cgalMesh("bull"), 5000, 3000), "bull disk");
  expectBetterAnglesThanLSCM(
    geodesicDisk(densecorr::testing::cgalMesh("cow"), 100, 2000), "cow disk");
  expectBetterAnglesThanLSCM(
    geodesicDisk(densecorr::testing::cgalMesh("hand"), 500, 1500), "hand disk");
  expectBetterAnglesThanLSCM(
    geodesicDisk(densecorr::testing::cgalMesh("mannequin-devil"), 5000, 5000), "mannequin disk");
}

TEST(ABF, StrayCornersStopNewtonWithoutMovingTheFlattening)
{
  // A vertex pushed almost onto the opposite edge of one of its triangles
  // gives that triangle angles far below the smallest optimal angle, where
  // Newton converges only linearly, as on the slivers of large scans. With a
  // share that lets such corners miss the tolerances on a part this small,
  // Newton stops once only they are left; the flattening must stay where full
  // convergence puts it.
  auto mesh = densecorr::testing::cgalMesh("nefertiti");
  const int f = static_cast<int>(mesh.triangles.rows() / 2);
  const Eigen::RowVector3d edge =
    0.5 * (mesh.points.row(mesh.triangles(f, 1)) + mesh.points.row(mesh.triangles(f, 2)));
  mesh.points.row(mesh.triangles(f, 0)) =
    edge + 0.003 * (mesh.points.row(mesh.triangles(f, 0)) - edge);
  densecorr::ABFOptions strict;
  strict.strayShare = 0.0;
  densecorr::ABFOptions stray;
  stray.strayShare = 1e-3;
  const auto full = densecorr::flattenABF(mesh.points, mesh.triangles, strict);
  const auto early = densecorr::flattenABF(mesh.points, mesh.triangles, stray);
  ASSERT_TRUE(full.converged && early.converged) << full.note << "\n" << early.note;
  EXPECT_LT(early.iterations, full.iterations) << full.note << "\n" << early.note;
  EXPECT_GT(early.constraintError, strict.constraintTolerance) << early.note;
  EXPECT_LE(early.constraintError, stray.strayConstraintTolerance);
  const double size = (full.uv.colwise().maxCoeff() - full.uv.colwise().minCoeff()).norm();
  EXPECT_LT((early.uv - full.uv).rowwise().norm().maxCoeff(), 1e-3 * size);
}

TEST(ABF, ReportsConvergence)
{
  const auto mesh = densecorr::testing::cgalMesh("nefertiti");
  const auto result = densecorr::flattenABF(mesh.points, mesh.triangles);
  ASSERT_EQ(result.method, densecorr::FlattenMethod::ABF) << result.note;
  EXPECT_TRUE(result.converged);
  EXPECT_GT(result.iterations, 0);
  EXPECT_LE(result.constraintError, densecorr::ABFOptions{}.constraintTolerance);
  EXPECT_LT(result.gradientNorm, 1e-3);
  EXPECT_GT(result.secondsPerIteration, 0.0);
  EXPECT_GE(result.seconds, result.secondsPerIteration * result.iterations);
  EXPECT_NE(result.note.find("ABF++ converged in"), std::string::npos) << result.note;
  EXPECT_EQ(result.angles.size(), 3 * mesh.triangleCount());
  // The angles reconstruct the same flattening with the caller's own pins.
  densecorr::Indices pinned(2);
  pinned << 0, 1;
  const densecorr::Points2 again = densecorr::reconstructFromAngles(mesh.triangles, result.angles,
    pinned, (densecorr::Points2(2, 2) << result.uv.row(0), result.uv.row(1)).finished());
  EXPECT_LT((again - result.uv).cwiseAbs().maxCoeff(), 1e-6 * result.uv.cwiseAbs().maxCoeff());
}

TEST(ABF, KeepsTheLessStretchedOfItsLastAnglesAndLSCMWhenTheIterationCapIsReached)
{
  const auto part = geodesicDisk(densecorr::testing::cgalMesh("hand"), 500, 800);
  const auto lscm = densecorr::measureDistortion(
    part.points, part.triangles, densecorr::flattenLSCM(part.points, part.triangles));
  for (const int cap : {0, 2})
  {
    densecorr::ABFOptions options;
    options.maxIterations = cap;
    const auto result = densecorr::flattenABF(part.points, part.triangles, options);
    EXPECT_FALSE(result.converged);
    EXPECT_EQ(result.iterations, cap);
    EXPECT_NE(result.note.find("did not converge in " + std::to_string(cap) + " iterations"),
      std::string::npos)
      << result.note;
    const auto distortion = densecorr::measureDistortion(part.points, part.triangles, result.uv);
    EXPECT_LE(distortion.flippedCount, lscm.flippedCount) << result.note;
    if (distortion.flippedCount == 0 && lscm.flippedCount == 0)
    {
      EXPECT_LE(distortion.stretchL2, lscm.stretchL2 * (1.0 + 1e-12)) << result.note;
    }
    if (result.method == densecorr::FlattenMethod::LSCM)
    {
      EXPECT_NE(result.note.find("fell back to LSCM"), std::string::npos) << result.note;
      EXPECT_EQ(result.uv, densecorr::flattenLSCM(part.points, part.triangles));
      EXPECT_EQ(result.angles, densecorr::cornerAngles(part.points, part.triangles));
    }
    else
    {
      EXPECT_NE(result.note.find("kept ABF++'s"), std::string::npos) << result.note;
    }
  }
  // Two Newton steps already meet the constraints closely enough for their
  // angles to beat LSCM, which folds, on this curved part.
  ASSERT_GT(lscm.flippedCount, 0);
  densecorr::ABFOptions twoSteps;
  twoSteps.maxIterations = 2;
  const auto twoStepResult = densecorr::flattenABF(part.points, part.triangles, twoSteps);
  EXPECT_EQ(twoStepResult.method, densecorr::FlattenMethod::ABF) << twoStepResult.note;
  EXPECT_EQ(
    densecorr::measureDistortion(part.points, part.triangles, twoStepResult.uv).flippedCount, 0);
}

TEST(ABF, NeedlesAndZeroAreaTrianglesDoNotStopIt)
{
  auto part = geodesicDisk(densecorr::testing::cgalMesh("hand"), 500, 800);
  const int faceCount = part.triangleCount();
  int splits = 0;
  for (int f = 0; f < faceCount; f += 53)
  {
    splits += splitEdge(part, f, f % 2 == 0 ? 0.5 : 1e-6, f % 2 == 0);
  }
  ASSERT_GE(splits, 10);
  const Eigen::VectorXd angles3d = densecorr::cornerAngles(part.points, part.triangles);
  ASSERT_LT(angles3d.minCoeff(), 1e-5); // the part has needles and flat caps
  ASSERT_GT(angles3d.maxCoeff(), pi - 1e-9);
  const Comparison c = compareWithLSCM(part);
  ASSERT_EQ(c.abf.method, densecorr::FlattenMethod::ABF) << c.abf.note;
  EXPECT_TRUE(c.abf.converged);
  EXPECT_EQ(c.abfDistortion.flippedCount, 0);
  EXPECT_EQ(c.abfDistortion.degenerateCount, 0);
  EXPECT_LT(c.abfDistortion.angleErrorMean, c.lscmDistortion.angleErrorMean);
  EXPECT_LT(c.abfDistortion.stretchL2, c.lscmDistortion.stretchL2);
}

TEST(ABF, SaysWhereALongProtrusionShrinksBeyondDoublePrecision)
{
  // Any angle-preserving free-boundary flattening shrinks a tube
  // exponentially along its length: here by far more than 1e-16.
  const auto part = finger(0.05, 2.0, 12, 160);
  const auto result = densecorr::flattenABF(part.points, part.triangles);
  EXPECT_LT(result.smallestAreaScale, densecorr::protrusionAreaScale);
  EXPECT_NE(result.note.find("long closed-ended protrusion"), std::string::npos) << result.note;
  // The place named is near the tip, not near the open end.
  const auto at = result.note.find("near (");
  ASSERT_NE(at, std::string::npos) << result.note;
  std::istringstream place(result.note.substr(at + 6));
  double x = 0.0, y = 0.0, z = 0.0;
  place >> x >> y >> z;
  EXPECT_GT(z, 1.0) << result.note;

  const auto shortFinger = finger(0.05, 0.1, 12, 20);
  const auto shortResult = densecorr::flattenABF(shortFinger.points, shortFinger.triangles);
  EXPECT_GT(shortResult.smallestAreaScale, densecorr::protrusionAreaScale);
  EXPECT_EQ(shortResult.note.find("protrusion"), std::string::npos) << shortResult.note;
}

TEST(ABF, TubeLikePartStaysUnfolded)
{
  // Around the bull's vertex 0 the part runs up a narrow, strongly curved
  // region that LSCM folds over; ABF++ keeps every triangle positive.
  const auto part = geodesicDisk(densecorr::testing::cgalMesh("bull"), 0, 3000);
  const Comparison c = compareWithLSCM(part);
  ASSERT_EQ(c.abf.method, densecorr::FlattenMethod::ABF) << c.abf.note;
  EXPECT_EQ(c.abfDistortion.flippedCount, 0);
  EXPECT_GT(c.lscmDistortion.flippedCount, 0);
}

TEST(ABF, TinyParts)
{
  densecorr::Points V(3, 3);
  V << 0, 0, 0, 2, 0, 1, 0, 1, 3;
  densecorr::Triangles F(1, 3);
  F << 0, 1, 2;
  const auto single = densecorr::flattenABF(V, F);
  EXPECT_EQ(single.method, densecorr::FlattenMethod::ABF) << single.note;
  EXPECT_EQ(single.iterations, 0);
  EXPECT_NEAR(densecorr::measureDistortion(V, F, single.uv).stretchLinf, 1.0, 1e-12);

  // A fan of six triangles around a raised apex: one interior vertex whose
  // angles sum to less than 2 pi.
  densecorr::Points fan(7, 3);
  fan.row(0) << 0, 0, 0.8;
  for (int k = 0; k < 6; ++k)
  {
    fan.row(k + 1) << std::cos(k * pi / 3), std::sin(k * pi / 3), 0;
  }
  densecorr::Triangles fanTriangles(6, 3);
  for (int k = 0; k < 6; ++k)
  {
    fanTriangles.row(k) << 0, k + 1, (k + 1) % 6 + 1;
  }
  const auto result = densecorr::flattenABF(fan, fanTriangles);
  ASSERT_EQ(result.method, densecorr::FlattenMethod::ABF) << result.note;
  EXPECT_TRUE(result.converged);
  double apex = 0.0;
  for (int k = 0; k < 6; ++k)
  {
    apex += result.angles[3 * k];
  }
  EXPECT_NEAR(apex, 2.0 * pi, 1e-9);
  EXPECT_EQ(densecorr::measureDistortion(fan, fanTriangles, result.uv).flippedCount, 0);
}

TEST(ABF, RejectsPartsThatAreNotDisks)
{
  const auto expectError = [](const densecorr::TriangleMesh& mesh, const std::string& words)
  {
    try
    {
      densecorr::flattenABF(mesh.points, mesh.triangles);
      ADD_FAILURE() << "no error; expected one saying '" << words << "'";
    }
    catch (const densecorr::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
    }
  };
  expectError(densecorr::testing::cgalMesh("sphere"), "closed");
  expectError(wrappedGrid(12, 4, false), "2 boundary loops");
  auto punctured = wrappedGrid(12, 8, true);
  punctured.triangles.conservativeResize(punctured.triangleCount() - 1, 3);
  expectError(punctured, "1 handle");
  densecorr::TriangleMesh twoPieces;
  twoPieces.points.resize(6, 3);
  twoPieces.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  twoPieces.triangles.resize(2, 3);
  twoPieces.triangles << 0, 1, 2, 3, 4, 5;
  expectError(twoPieces, "2 connected components");
  auto notFinite =
    gridSurface(2, 2, [](double s, double t) { return Eigen::RowVector3d(s, t, 0); });
  notFinite.points(4, 2) = std::nan("");
  expectError(notFinite, "not finite");
}
