// SPDX-License-Identifier: GPL-3.0-or-later
#include "SyntheticMeshes.h"
#include "densecorr/BoundaryTransfer.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace densecorr;

/// A bumpy disk part (a grid lifted by a smooth height) with landmarks at
/// the four corners of its square boundary.
struct Part
{
  Points positions;
  Triangles triangles;
  Indices landmark;
};

Part bumpySquare(int n)
{
  auto mesh = densecorr::testing::grid(n, n, 1.0 / n);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    mesh.points(v, 2) = 0.1 * std::sin(3.0 * mesh.points(v, 0)) * std::cos(2.0 * mesh.points(v, 1));
  }
  Part part{mesh.points, mesh.triangles, Indices::Constant(mesh.vertexCount(), -1)};
  const int corners[4] = {0, n, (n + 1) * (n + 1) - 1, n * (n + 1)};
  for (int c = 0; c < 4; ++c)
  {
    part.landmark[corners[c]] = c;
  }
  return part;
}
/// The part flattened as `moved` (a similarity of `reference`) transfers onto
/// `reference` exactly, unfolded, with all its boundary vertices.
void expectComesBackExactly(
  const Part& part, const Points2& reference, const Points2& moved, int boundaryVertices)
{
  const FlatPart ref{part.positions, reference, part.triangles, part.landmark};
  const FlatPart mov{part.positions, moved, part.triangles, part.landmark};
  const auto result = transferBoundary(ref, mov);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_EQ(result.boundaryVertices, boundaryVertices);
  EXPECT_LT((result.uv - reference).cwiseAbs().maxCoeff(), 1e-9);
}
} // namespace

TEST(BoundaryTransfer, APartFlattenedTwiceUnderASimilarityComesBackExactly)
{
  const Part part = bumpySquare(12);
  const Points2 reference = part.positions.leftCols<2>();
  // The same flattening rotated, scaled and moved.
  const double c = std::cos(0.7) * 1.8;
  const double s = std::sin(0.7) * 1.8;
  Points2 moved(reference.rows(), 2);
  for (Eigen::Index v = 0; v < reference.rows(); ++v)
  {
    moved.row(v) << c * reference(v, 0) - s * reference(v, 1) + 3.0,
      s * reference(v, 0) + c * reference(v, 1) - 1.0;
  }
  expectComesBackExactly(part, reference, moved, 48);
}

TEST(BoundaryTransfer, ABoundaryWithOneLandmarkIsOneArcAllTheWayRound)
{
  Part part = bumpySquare(10);
  part.landmark.setConstant(-1);
  part.landmark[0] = 0;
  const Points2 reference = part.positions.leftCols<2>();
  Points2 moved = 0.5 * reference;
  moved.col(0).array() += 2.0;
  expectComesBackExactly(part, reference, moved, 40);
}

TEST(BoundaryTransfer, BoundaryLandsOnTheReferenceBoundaryAtTheSameArcLengthRatio)
{
  // Two different tessellations of one bumpy square: 12 and 17 segments a side.
  const Part fine = bumpySquare(17);
  const Part coarse = bumpySquare(12);
  const Points2 fineUV = fine.positions.leftCols<2>();
  const Points2 coarseUV = 0.5 * coarse.positions.leftCols<2>();
  const auto result = transferBoundary({fine.positions, fineUV, fine.triangles, fine.landmark},
    {coarse.positions, coarseUV, coarse.triangles, coarse.landmark});
  EXPECT_EQ(result.flipped, 0);
  // The reference boundary is the unit square's, and the grids are uniform:
  // the coarse boundary vertices land on it at their own grid positions.
  const Indices loop =
    diskBoundaryLoop(coarse.triangles, static_cast<int>(coarse.positions.rows()));
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    const Eigen::RowVector2d expected = coarse.positions.row(loop[i]).leftCols<2>();
    EXPECT_LT((result.uv.row(loop[i]) - expected).norm(), 2e-2) << "boundary vertex " << loop[i];
  }
}

TEST(BoundaryTransfer, MirroredLandmarkOrderIsAFlippedCorrespondence)
{
  const Part part = bumpySquare(6);
  Part mirrored = part;
  // Swap the landmarks of two opposite corners: the cyclic order reverses.
  std::swap(mirrored.landmark[6], mirrored.landmark[48 - 6]);
  const Points2 uv = part.positions.leftCols<2>();
  try
  {
    transferBoundary({part.positions, uv, part.triangles, part.landmark},
      {mirrored.positions, uv, mirrored.triangles, mirrored.landmark});
    FAIL() << "a mirrored order was accepted";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("flipped correspondence"), std::string::npos)
      << error.what();
  }
}

TEST(BoundaryTransfer, AFoldedReferenceSendsBothPartsOntoACommonDiskWhereNeitherFolds)
{
  // The reference flattening with one interior vertex pushed through its
  // neighbours, as a flattening that folds (an LSCM fallback) leaves it.
  const Part part = bumpySquare(12);
  Points2 reference = part.positions.leftCols<2>();
  const int pushed = 5 * 13 + 5;
  reference.row(pushed) += Eigen::RowVector2d(0.2, 0.15);
  ASSERT_GT(countFlipped(part.triangles, reference), 0);
  const Points2 moved = 2.0 * part.positions.leftCols<2>();
  const auto result = transferBoundary({part.positions, reference, part.triangles, part.landmark},
    {part.positions, moved, part.triangles, part.landmark});
  ASSERT_EQ(result.referenceUV.rows(), reference.rows());
  EXPECT_EQ(countFlipped(part.triangles, result.referenceUV), 0);
  EXPECT_EQ(result.flipped, 0);
  // Both copies of the part share the boundary correspondence, so on the
  // common disk they coincide along the whole boundary and the corners
  // (the landmarks) meet exactly.
  const Indices loop = diskBoundaryLoop(part.triangles, static_cast<int>(part.positions.rows()));
  const double radius =
    (result.referenceUV.row(loop[0]) - result.referenceUV.colwise().mean()).norm();
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    EXPECT_LT((result.uv.row(loop[i]) - result.referenceUV.row(loop[i])).norm(), 1e-9 * radius)
      << "boundary vertex " << loop[i];
  }
}

/// A flat strip, nx by ny cells of side h, with landmarks at its corners.
Part strip(int nx, int ny, double h)
{
  const auto mesh = densecorr::testing::grid(nx, ny, h);
  Part part{mesh.points, mesh.triangles, Indices::Constant(mesh.vertexCount(), -1)};
  const int corners[4] = {0, nx, (nx + 1) * (ny + 1) - 1, ny * (nx + 1)};
  for (int c = 0; c < 4; ++c)
  {
    part.landmark[corners[c]] = c;
  }
  return part;
}

/// The strip flattened wound 1.2 times round, angle-preserving as ABF++
/// is (the map exp(i k z)): it folds nowhere but lies over itself, as a
/// slit hand's spread fingers can, so no one-to-one map has that boundary.
Points2 wound(const Part& part)
{
  const double k = 2.4 * pi / part.positions.col(0).maxCoeff();
  Points2 uv(part.positions.rows(), 2);
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    const double angle = k * part.positions(v, 0);
    const double radius = std::exp(-k * part.positions(v, 1));
    uv.row(v) << radius * std::cos(angle), radius * std::sin(angle);
  }
  return uv;
}

/// Transfers `moving` flattened straight onto `reference` flattened wound,
/// and checks that both end one-to-one: no folds, simple boundaries, and the
/// corner landmarks on their partners.
BoundaryTransferResult expectUnwound(const Part& reference, const Part& moving)
{
  const Points2 referenceUV = wound(reference);
  const Indices referenceLoop =
    diskBoundaryLoop(reference.triangles, static_cast<int>(reference.positions.rows()));
  EXPECT_EQ(countFlipped(reference.triangles, referenceUV), 0);
  EXPECT_FALSE(isSimplePolygon(referenceUV(referenceLoop, Eigen::all)));
  const Points2 straight = moving.positions.leftCols<2>();
  auto result =
    transferBoundary({reference.positions, referenceUV, reference.triangles, reference.landmark},
      {moving.positions, straight, moving.triangles, moving.landmark});
  EXPECT_EQ(result.referenceUV.rows(), referenceUV.rows());
  if (result.referenceUV.rows() != referenceUV.rows())
  {
    return result;
  }
  const Indices movingLoop =
    diskBoundaryLoop(moving.triangles, static_cast<int>(moving.positions.rows()));
  EXPECT_EQ(countFlipped(reference.triangles, result.referenceUV), 0);
  EXPECT_EQ(result.flipped, 0);
  EXPECT_TRUE(isSimplePolygon(result.referenceUV(referenceLoop, Eigen::all)));
  EXPECT_TRUE(isSimplePolygon(result.uv(movingLoop, Eigen::all)));
  for (int c = 0; c < 4; ++c)
  {
    int r = 0;
    int m = 0;
    while (reference.landmark[r] != c)
    {
      ++r;
    }
    while (moving.landmark[m] != c)
    {
      ++m;
    }
    EXPECT_LT((result.uv.row(m) - result.referenceUV.row(r)).norm(), 1e-9) << "corner " << c;
  }
  return result;
}

TEST(BoundaryTransfer, AReferenceBoundaryThatLapsOverItselfSendsIdenticalPartsOntoACommonDisk)
{
  // Two copies of one tessellation: on the common disk they coincide, so
  // the disk's map between them is the identity.
  const Part part = strip(120, 3, 0.1);
  const auto result = expectUnwound(part, part);
  EXPECT_EQ(result.commonDisk, CommonDisk::LessDistorted);
  EXPECT_FALSE(result.openedBoundary);
}

TEST(BoundaryTransfer, AReferenceBoundaryThatLapsOverItselfIsOpenedForAnotherTessellation)
{
  // A strip that tapers, in coarser triangles: the disk squeezes both into
  // its circle, each in its own way; the opened boundary keeps them strips.
  Part tapered = strip(80, 2, 0.15);
  for (Eigen::Index v = 0; v < tapered.positions.rows(); ++v)
  {
    tapered.positions(v, 1) *= 0.5 + tapered.positions(v, 0) / 12.0;
  }
  const auto result = expectUnwound(strip(120, 3, 0.1), tapered);
  EXPECT_EQ(result.commonDisk, CommonDisk::No);
  EXPECT_TRUE(result.openedBoundary);
}
