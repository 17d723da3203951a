// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/CageDeformer.h"
#include "densecorr/DiskTopology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using namespace densecorr;

struct PlanarDisk
{
  Triangles triangles;
  Points2 uv;
  Indices boundary;
};

/// The unit square as an n by n grid, flattened.
PlanarDisk square(int n)
{
  const auto mesh = densecorr::testing::grid(n, n, 1.0 / n);
  PlanarDisk disk{mesh.triangles, mesh.points.leftCols<2>(), {}};
  disk.boundary = diskBoundaryLoop(mesh.triangles, mesh.vertexCount());
  return disk;
}

int nearestVertex(const Points2& uv, double x, double y)
{
  Eigen::Index best;
  (uv.rowwise() - Eigen::RowVector2d(x, y)).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

double area(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b, const Eigen::RowVector2d& c)
{
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double totalArea(const Triangles& F, const Points2& uv)
{
  double sum = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    sum += area(uv.row(F(f, 0)), uv.row(F(f, 1)), uv.row(F(f, 2)));
  }
  return sum;
}

/// The deformed part is a fold-free triangulation of the same polygon, and
/// its pieces tile the part as it came: every triangle has positive area,
/// the areas add up to the polygon's, and each added point lies in its
/// origin triangle, where its weights put it back on the part.
void expectValidPart(const PlanarDisk& disk, const CageResult& result)
{
  const auto own = disk.uv.rows();
  ASSERT_EQ(result.uv.rows(), own + result.pointOrigin.size());
  ASSERT_EQ(result.triangles.rows(), result.triangleOrigin.size());
  for (Eigen::Index f = 0; f < result.triangles.rows(); ++f)
  {
    EXPECT_GT(area(result.uv.row(result.triangles(f, 0)), result.uv.row(result.triangles(f, 1)),
                result.uv.row(result.triangles(f, 2))),
      0.0)
      << "triangle " << f;
  }
  const double polygon = totalArea(disk.triangles, disk.uv);
  EXPECT_NEAR(totalArea(result.triangles, result.uv), polygon, 1e-12 * polygon);
  // Where the pieces came from: the added points at their origin weights.
  Points2 original = Points2::Zero(result.uv.rows(), 2);
  original.topRows(own) = disk.uv;
  for (Eigen::Index a = 0; a < result.pointOrigin.size(); ++a)
  {
    EXPECT_GE(result.pointWeights.row(a).minCoeff(), -1e-12);
    EXPECT_NEAR(result.pointWeights.row(a).sum(), 1.0, 1e-12);
    for (int k = 0; k < 3; ++k)
    {
      original.row(own + a) +=
        result.pointWeights(a, k) * disk.uv.row(disk.triangles(result.pointOrigin[a], k));
    }
  }
  EXPECT_NEAR(totalArea(result.triangles, original), polygon, 1e-9 * polygon);
}

/// A unit square grid with the triangles whose centres lie in the notch
/// x in (0.4, 0.6), y > 0.5 removed: a U-shaped part.
PlanarDisk notchedSquare(int n)
{
  auto mesh = densecorr::testing::grid(n, n, 1.0 / n);
  std::vector<Eigen::Vector3i> kept;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centre += mesh.points.row(mesh.triangles(f, k)).transpose() / 3.0;
    }
    if (!(centre.x() > 0.4 && centre.x() < 0.6 && centre.y() > 0.5))
    {
      kept.emplace_back(mesh.triangles.row(f).transpose());
    }
  }
  // Drop the vertices no triangle uses, keeping the order of the rest.
  std::vector<int> newId(mesh.vertexCount(), -1);
  for (const auto& triangle : kept)
  {
    for (int k = 0; k < 3; ++k)
    {
      newId[triangle[k]] = 0;
    }
  }
  PlanarDisk disk;
  disk.uv.resize(mesh.vertexCount(), 2);
  int used = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (newId[v] == 0)
    {
      newId[v] = used;
      disk.uv.row(used++) = mesh.points.row(v).leftCols<2>();
    }
  }
  disk.uv.conservativeResize(used, 2);
  disk.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      disk.triangles(static_cast<Eigen::Index>(f), k) = newId[kept[f][k]];
    }
  }
  disk.boundary = diskBoundaryLoop(disk.triangles, used);
  return disk;
}
/// The landmarks reach their targets through split, never folded, triangles.
void expectSplitNotFolded(const PlanarDisk& disk, const Indices& landmarks, const Points2& targets)
{
  const auto result = deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_EQ(result.repairedVertices, 0);
  EXPECT_GT(result.splitTriangles, 0);
  EXPECT_LT(result.residualAfter, 1e-9 * std::sqrt(2.0));
  expectValidPart(disk, result);
}
} // namespace

TEST(CageDeformer, LandmarkCrossingACageEdgeArrivesWithoutFolds)
{
  // A moves from (0.3, 0.3) to (0.7, 0.7), across the cage edges between B,
  // C and the boundary: the cage that fits the start folds at the end.
  const auto disk = square(30);
  Indices landmarks(3);
  landmarks << nearestVertex(disk.uv, 0.3, 0.3), nearestVertex(disk.uv, 0.7, 0.3),
    nearestVertex(disk.uv, 0.3, 0.7);
  Points2 targets(3, 2);
  targets << 0.7, 0.7, 0.7, 0.3, 0.3, 0.7;
  const auto result = deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_GT(result.residualBefore, 0.5);
  EXPECT_LT(result.residualAfter, 1e-9);
  EXPECT_GT(result.steps, 1);
  // The boundary does not move.
  for (Eigen::Index b = 0; b < disk.boundary.size(); ++b)
  {
    EXPECT_EQ(result.uv.row(disk.boundary[b]), disk.uv.row(disk.boundary[b]));
  }
}

TEST(CageDeformer, EightyLandmarksFollowASmoothSwirl)
{
  // The detailed humanoids of the paper carry about 80 landmarks on a part.
  const auto disk = square(60);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> inside(0.15, 0.85);
  std::vector<int> chosen;
  while (chosen.size() < 80)
  {
    const int v = nearestVertex(disk.uv, inside(random), inside(random));
    if (std::find(chosen.begin(), chosen.end(), v) == chosen.end())
    {
      chosen.push_back(v);
    }
  }
  Indices landmarks = Eigen::Map<Indices>(chosen.data(), 80);
  Points2 targets(80, 2);
  for (int l = 0; l < 80; ++l)
  {
    const Eigen::RowVector2d x = disk.uv.row(landmarks[l]) - Eigen::RowVector2d(0.5, 0.5);
    const double angle = 0.6 * (0.5 - x.norm());
    targets.row(l) << 0.5 + std::cos(angle) * x.x() - std::sin(angle) * x.y(),
      0.5 + std::sin(angle) * x.x() + std::cos(angle) * x.y();
  }
  const auto result = deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_LT(result.residualAfter, 1e-9);
  EXPECT_EQ(result.cageVertices, disk.boundary.size() + 80);
}

TEST(CageDeformer, DetourAroundANotchArrivesWithoutFolds)
{
  // A U-shaped part: the straight way from one arm to the other leaves it,
  // so the landmark goes round the notch. Dragging a fixed mesh that far
  // folds the triangles that straddle the cage edges it squeezes against
  // the notch; split along those edges, no triangle folds.
  const auto disk = notchedSquare(40);
  Indices landmarks(1);
  landmarks << nearestVertex(disk.uv, 0.25, 0.55);
  Points2 targets(1, 2);
  targets << 0.75, 0.55;
  expectSplitNotFolded(disk, landmarks, targets);
}

TEST(CageDeformer, CoarseTrianglesAcrossCageEdgesAreSplitNotFolded)
{
  // A coarse part whose four landmarks turn a quarter round the centre: the
  // cage spans the landmarks, the part's centre and the triangles about it
  // lie across its edges, and the twist folds them under the stepped cage
  // unless they are split (the paper's section 5.2).
  const auto disk = square(8);
  Indices landmarks(4);
  Points2 targets(4, 2);
  for (int l = 0; l < 4; ++l)
  {
    const double start = l * M_PI / 2.0;
    const double end = start + M_PI / 2.0;
    landmarks[l] =
      nearestVertex(disk.uv, 0.5 + 0.25 * std::cos(start), 0.5 + 0.25 * std::sin(start));
    targets.row(l) << 0.5 + 0.25 * std::cos(end), 0.5 + 0.25 * std::sin(end);
  }
  expectSplitNotFolded(disk, landmarks, targets);
}

TEST(CageDeformer, TargetsFarOutsideThePartAreRefused)
{
  const auto disk = square(10);
  Indices landmarks(1);
  landmarks << nearestVertex(disk.uv, 0.5, 0.5);
  Points2 targets(1, 2);
  targets << 1.5, 0.5;
  EXPECT_THROW(deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets), Error);
}

TEST(CageDeformer, ATargetInTheSliverJustOutsideIsDrawnInside)
{
  // Where the partner's boundary bulges between this part's boundary
  // vertices, a partner landmark next to it lies just outside this polygon.
  const auto disk = square(10);
  Indices landmarks(1);
  landmarks << nearestVertex(disk.uv, 0.5, 0.5);
  Points2 targets(1, 2);
  targets << 1.0 + 1e-4, 0.45;
  const auto result = deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_GE(result.residualAfter, 1e-4 * (1.0 - 1e-9));
  EXPECT_LT(result.residualAfter, 1.01e-4);
  const Eigen::RowVector2d arrived = result.uv.row(landmarks[0]);
  EXPECT_LT(arrived.x(), 1.0);
  expectValidPart(disk, result);
}
