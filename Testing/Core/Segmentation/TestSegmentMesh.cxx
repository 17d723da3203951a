// SPDX-License-Identifier: GPL-3.0-or-later
#include "SegmentedSpheres.h"

#include <gtest/gtest.h>

namespace
{
using namespace densecorr;
namespace dt = densecorr::testing;

TEST(SegmentMesh, EveryPointIsWhereItsInputLocationSays)
{
  const TriangleMesh sphere = dt::cgalMesh("sphere");
  const Segmentation segmentation = dt::segmentedSphere(Side::Source);
  const SegmentedMesh& mesh = segmentation.mesh;
  ASSERT_EQ(mesh.inputPoints, sphere.vertexCount());
  ASSERT_EQ(mesh.ownPoints, sphere.vertexCount());
  ASSERT_EQ(mesh.patchStart, sphere.triangleCount());
  for (int v = 0; v < mesh.pointCount(); ++v)
  {
    const int t = mesh.inputTriangleOfPoint[v];
    ASSERT_GE(t, 0) << "point " << v;
    Eigen::RowVector3d carried = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      carried += mesh.inputBarycentric(v, k) * sphere.points.row(mesh.inputTriangles(t, k));
    }
    ASSERT_LT((carried - mesh.position.row(v)).norm(), 1e-12) << "point " << v;
    if (mesh.originalPoint[v] >= 0)
    {
      ASSERT_EQ(mesh.position.row(v), sphere.points.row(mesh.originalPoint[v]));
    }
  }
}

TEST(SegmentMesh, TheClosedPathCutsTheSphereIntoTwoDisksThatShareItsLandmarks)
{
  const Segmentation segmentation = dt::segmentedSphere(Side::Source);
  ASSERT_EQ(segmentation.parts.size(), 2u);
  for (const auto& part : segmentation.parts)
  {
    EXPECT_TRUE(part.isDisk());
    EXPECT_EQ(part.landmarks.size(), 6u);
  }
  EXPECT_EQ(segmentation.segments.size(), 5u);
  EXPECT_TRUE(segmentation.warnings.empty());
  const auto sets = partLandmarkSets(segmentation.mesh);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0], segmentation.parts[0].landmarks);
  EXPECT_EQ(sets[1], segmentation.parts[1].landmarks);
}

} // namespace
