// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/OFFReader.h"

#include <gtest/gtest.h>

#include <sstream>

TEST(OFFReader, ReadsCGALMeshWithCounts)
{
  const auto mesh = densecorr::testing::cgalMesh("bull");
  EXPECT_EQ(mesh.vertexCount(), 6200);
  EXPECT_EQ(mesh.triangleCount(), 12396);
  EXPECT_GE(mesh.triangles.minCoeff(), 0);
  EXPECT_LT(mesh.triangles.maxCoeff(), mesh.vertexCount());
}

TEST(OFFReader, FansPolygonsFromTheirFirstCorner)
{
  std::istringstream in(
    "OFF\n# a pentagon and a triangle\n6 2 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n"
    "5 5 5\n5 0 1 2 3 4\n3 0 4 5 255 0 0\n");
  const auto mesh = densecorr::readOFF(in, "pentagon.off");
  ASSERT_EQ(mesh.triangleCount(), 4);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(0, 3, 4));
  EXPECT_EQ(mesh.triangles.row(3), Eigen::RowVector3i(0, 4, 5));
}

TEST(OFFReader, ErrorsNameFileAndLine)
{
  std::istringstream in("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  try
  {
    densecorr::readOFF(in, "bad.off");
    FAIL() << "out-of-range index accepted";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_STREQ(error.what(), "bad.off:6: face 0 refers to vertex 7 of 3");
  }
}
