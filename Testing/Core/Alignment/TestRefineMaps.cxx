// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentedSpheres.h"

#include "densecorr/DeformByCages.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Geometry.h"
#include "densecorr/RefineMaps.h"
#include "densecorr/TransferBoundaries.h"

#include <gtest/gtest.h>

#include <set>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

/// Each point of `mesh` on a part's boundary or at a landmark.
std::vector<bool> fixedPoints(const SegmentedMesh& mesh)
{
  std::vector<bool> fixed(mesh.pointCount(), false);
  for (const PartIndex& part : indexParts(mesh, "source"))
  {
    const Indices loop =
      diskBoundaryLoop(part.triangles, static_cast<int>(part.globalPoint.size()));
    for (Eigen::Index i = 0; i < loop.size(); ++i)
    {
      fixed[part.globalPoint[loop[i]]] = true;
    }
  }
  for (int v = 0; v < mesh.pointCount(); ++v)
  {
    fixed[v] = fixed[v] || mesh.landmarkOfPoint[v] >= 0;
  }
  return fixed;
}

/// The sphere onto the ellipsoid (a non-isometric pair): both hemispheres
/// get a lower energy, no fold, and every seam point and landmark keeps its
/// planar position to the last bit, so the map stays continuous and exact
/// at the landmarks.
TEST(RefineMaps, EveryPartLowersItsEnergyWithoutAFoldSeamsAndLandmarksFixed)
{
  SegmentedMesh source = dt::flattenedSphere(Side::Source);
  SegmentedMesh target = dt::flattenedSphere(Side::Target);
  const auto pairing =
    pairParts(partLandmarkSets(source), partLandmarkSets(target), source.landmarkNames);
  transferBoundaries(source, target, pairing);
  deformByCages(source, target, pairing);
  const SegmentedMesh aligned = source;
  std::vector<double> progress;
  MapRefinementOptions options;
  options.progress = [&](double fraction) { progress.push_back(fraction); };
  const auto result = refineMaps(source, target, pairing, options);
  EXPECT_TRUE(result.warnings.empty());
  ASSERT_EQ(result.parts.size(), 2u);
  for (const PartRefinement& part : result.parts)
  {
    EXPECT_TRUE(part.refined) << part.skipped;
    EXPECT_GT(part.iterations, 0);
    EXPECT_LT(part.after.energy, part.before.energy);
    EXPECT_LE(part.after.areaMean, part.before.areaMean);
  }
  EXPECT_EQ(countFlipped(source.triangles, source.planar), 0);
  const auto fixed = fixedPoints(aligned);
  int moved = 0;
  for (int v = 0; v < source.pointCount(); ++v)
  {
    if (fixed[v])
    {
      EXPECT_EQ(source.planar.row(v), aligned.planar.row(v)) << v;
    }
    moved += (source.planar.row(v) - aligned.planar.row(v)).norm() > 1e-9 ? 1 : 0;
  }
  EXPECT_GT(moved, source.pointCount() / 2);
  EXPECT_EQ(result.after.area.size(), source.triangleCount());
  EXPECT_LT(result.after.summary().energy, result.before.summary().energy);
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  EXPECT_LE(progress.back(), 1.0);
}

} // namespace
