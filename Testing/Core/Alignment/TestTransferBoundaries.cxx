// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentedSpheres.h"

#include "densecorr/TransferBoundaries.h"

#include <gtest/gtest.h>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

/// Planar position of landmark `landmark` in part `part` of `mesh`.
Eigen::RowVector2d landmarkIn(const SegmentedMesh& mesh, int part, int landmark)
{
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.triangles(f, k);
      if (mesh.partOfTriangle[f] == part && mesh.landmarkOfPoint[v] == landmark)
      {
        return mesh.planar.row(v);
      }
    }
  }
  ADD_FAILURE() << "landmark " << landmark << " not in part " << part;
  return Eigen::RowVector2d::Zero();
}

TEST(TransferBoundaries, EachPairsBoundaryLandmarksMeetAndOneSideGaveTheBoundary)
{
  SegmentedMesh source = dt::flattenedSphere(Side::Source);
  SegmentedMesh target = dt::flattenedSphere(Side::Target);
  const auto pairing =
    pairParts(partLandmarkSets(source), partLandmarkSets(target), source.landmarkNames);
  const auto result = transferBoundaries(source, target, pairing);
  EXPECT_TRUE(result.warnings.empty());
  for (int p = 0; p < 2; ++p)
  {
    const int q = pairing.targetOfSource[p];
    EXPECT_EQ(result.source.partner[p], q);
    EXPECT_EQ(result.source.gaveBoundary[p] + result.target.gaveBoundary[q], 1);
    EXPECT_EQ(result.source.flipped[p] + result.target.flipped[q], 0);
    // The five path landmarks (e0-e4) are on both parts' boundaries.
    for (int landmark = 0; landmark < 5; ++landmark)
    {
      EXPECT_LT((landmarkIn(source, p, landmark) - landmarkIn(target, q, landmark)).norm(), 1e-9);
    }
  }
}

TEST(TransferBoundaries, WithoutStageTwosStretchItSaysWhatToRunFirst)
{
  SegmentedMesh source = dt::flattenedSphere(Side::Source);
  SegmentedMesh target = dt::flattenedSphere(Side::Target);
  const auto pairing =
    pairParts(partLandmarkSets(source), partLandmarkSets(target), source.landmarkNames);
  target.partStretchL2.resize(0);
  EXPECT_THROW(
    {
      try
      {
        transferBoundaries(source, target, pairing);
      }
      catch (const Error& error)
      {
        EXPECT_NE(std::string(error.what()).find("target: has no stretch"), std::string::npos);
        throw;
      }
    },
    Error);
}

} // namespace
