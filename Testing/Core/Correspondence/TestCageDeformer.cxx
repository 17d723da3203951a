// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/CageDeformer.h"
#include "densecorr/DiskTopology.h"

#include <gtest/gtest.h>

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

TEST(CageDeformer, LongDetourAroundANotchArrivesAndCountsItsFolds)
{
  // A U-shaped part: the straight way from one arm to the other leaves it,
  // so the landmark goes round the notch. Dragging the part that far folds
  // the triangles it squeezes against the notch (a piecewise-affine map of a
  // fixed mesh cannot follow such a twist): the result must say so.
  auto mesh = densecorr::testing::grid(40, 40, 1.0 / 40);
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
  Triangles triangles(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f)
  {
    triangles.row(static_cast<Eigen::Index>(f)) = kept[f].transpose();
  }
  // Drop the vertices no triangle uses, keeping the order of the rest.
  std::vector<int> newId(mesh.vertexCount(), -1);
  int used = 0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      newId[triangles(f, k)] = 0;
    }
  }
  Points2 uv(mesh.vertexCount(), 2);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    if (newId[v] == 0)
    {
      newId[v] = used;
      uv.row(used++) = mesh.points.row(v).leftCols<2>();
    }
  }
  uv.conservativeResize(used, 2);
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      triangles(f, k) = newId[triangles(f, k)];
    }
  }
  const Indices boundary = diskBoundaryLoop(triangles, used);
  Indices landmarks(1);
  landmarks << nearestVertex(uv, 0.25, 0.65);
  Points2 targets(1, 2);
  targets << 0.75, 0.65;
  const auto result = deformByCage(triangles, uv, boundary, landmarks, targets);
  EXPECT_LT(result.residualAfter, 1e-9);
  EXPECT_EQ(result.converged, result.flipped == 0);
  EXPECT_GT(result.shortenedSteps, 0);
  // Every vertex stays inside the part's unit-square hull, off the notch.
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    EXPECT_GE(result.uv.row(v).minCoeff(), -1e-12);
    EXPECT_LE(result.uv.row(v).maxCoeff(), 1.0 + 1e-12);
  }
}

TEST(CageDeformer, TargetsOutsideThePartAreRefused)
{
  const auto disk = square(10);
  Indices landmarks(1);
  landmarks << nearestVertex(disk.uv, 0.5, 0.5);
  Points2 targets(1, 2);
  targets << 1.5, 0.5;
  EXPECT_THROW(deformByCage(disk.triangles, disk.uv, disk.boundary, landmarks, targets), Error);
}
