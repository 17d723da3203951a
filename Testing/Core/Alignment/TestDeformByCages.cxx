// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentedSpheres.h"

#include "densecorr/DeformByCages.h"
#include "densecorr/TransferBoundaries.h"

#include <gtest/gtest.h>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

TEST(DeformByCages, EachPolePlacedOnItsPartnerWithoutAFold)
{
  SegmentedMesh source = dt::flattenedSphere(Side::Source);
  SegmentedMesh target = dt::flattenedSphere(Side::Target);
  const auto pairing =
    pairParts(partLandmarkSets(source), partLandmarkSets(target), source.landmarkNames);
  transferBoundaries(source, target, pairing);
  const SegmentedMesh before = source;
  const auto result = deformByCages(source, target, pairing);
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_EQ(result.table.interiorLandmarks, Indices::Ones(2));
  EXPECT_EQ(result.table.flipped.sum(), 0);
  EXPECT_EQ(result.table.converged, Indices::Ones(2));
  EXPECT_EQ(source.pointCount(), before.pointCount() + result.table.splitPoints.sum());
  for (const char* pole : {"north", "south"})
  {
    const auto name = std::find(source.landmarkNames.begin(), source.landmarkNames.end(), pole);
    const auto landmark = static_cast<int>(name - source.landmarkNames.begin());
    int s = 0, t = 0;
    while (source.landmarkOfPoint[s] != landmark)
    {
      ++s;
    }
    while (target.landmarkOfPoint[t] != landmark)
    {
      ++t;
    }
    EXPECT_LT((source.planar.row(s) - target.planar.row(t)).norm(), 1e-9) << pole;
    EXPECT_GT((before.planar.row(s) - target.planar.row(t)).norm(), 1e-6) << pole;
  }
  EXPECT_LT(result.table.residualAfter.maxCoeff(), 1e-9);
}

} // namespace
