// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "MeshFileWriting.h"
#include "densecorr/OBJReader.h"

#include <gtest/gtest.h>

#include <sstream>

namespace
{
std::string objError(const std::string& text)
{
  return densecorr::testing::readError(
    text, [](std::istream& in) { densecorr::readOBJ(in, "bad.obj"); });
}

const char* const squarePoints = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
} // namespace

TEST(OBJReader, RoundTripsExactlyInDoublePrecision)
{
  const auto mesh = densecorr::testing::withFullPrecision(densecorr::testing::cgalMesh("bull"));
  const std::string file = densecorr::testing::outputPath("bull_core.obj");
  densecorr::testing::writeFile(file, densecorr::testing::writeOBJ(mesh, false));
  const auto read = densecorr::readOBJ(file);
  EXPECT_EQ(read.points, mesh.points);
  EXPECT_EQ(read.triangles, mesh.triangles);
}

TEST(OBJReader, TextureCoordinatesAndNormalsNeverDuplicatePoints)
{
  // vtkOBJReader duplicated the points of every corner whose texture or
  // normal index differed from its vertex index; point i must stay the i-th v.
  const auto mesh = densecorr::testing::cgalMesh("bull");
  std::istringstream in(densecorr::testing::writeOBJ(mesh, true));
  const auto read = densecorr::readOBJ(in, "bull.obj");
  EXPECT_EQ(read.points, mesh.points);
  EXPECT_EQ(read.triangles, mesh.triangles);
}

TEST(OBJReader, FansPolygonsAndReadsEveryCornerForm)
{
  std::istringstream in(std::string("# a pentagon\n") + squarePoints +
    "v 2 2 0 1\nv 5 5 5 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\ng a\no b\ns 1\nusemtl m\nl 1 2\np 3\n"
    "f 1/1 2//1 3/1/1 -2 \\\n  4\nf -6 -2 -1 # a comment\n");
  const auto mesh = densecorr::readOBJ(in, "pentagon.obj");
  ASSERT_EQ(mesh.vertexCount(), 6);
  EXPECT_EQ(mesh.points.row(4), Eigen::RowVector3d(2, 2, 0));
  ASSERT_EQ(mesh.triangleCount(), 4);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 4));
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(0, 4, 3));
  EXPECT_EQ(mesh.triangles.row(3), Eigen::RowVector3i(0, 4, 5));
}

TEST(OBJReader, BadIndicesNameTheFaceAndLine)
{
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2 3\nf 1 3 99999999999\n"),
    "bad.obj:6: face 1 refers to vertex 99999999999 (1-based), more than densecorr can index");
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2 3\nf 1 3 7\n"),
    "bad.obj:6: face 1 refers to vertex 7 (1-based) of 4");
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2 0\n"),
    "bad.obj:5: face 0: '0' is not a vertex reference (1-based, or negative counting back)");
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2 -5\n"),
    "bad.obj:5: face 0 refers to vertex -5 (relative) with only 4 vertices before it");
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2\n"),
    "bad.obj:5: face 0 has 2 corners, at least 3 are needed");
  EXPECT_EQ(objError(std::string(squarePoints) + "f 1 2/x 3\n"),
    "bad.obj:5: face 0: '2/x' is not a corner (i, i/t, i//n or i/t/n)");
  // A face may name a vertex that a later line defines.
  std::istringstream in("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n");
  EXPECT_EQ(densecorr::readOBJ(in, "forward.obj").triangleCount(), 1);
}

TEST(OBJReader, NonFiniteOrMissingCoordinatesNameTheVertex)
{
  EXPECT_EQ(
    objError("v 0 0 0\nv 1 nan 0\n"), "bad.obj:2: vertex 1 has a non-finite coordinate (nan)");
  EXPECT_EQ(objError("v 0 0 0\nv 1 0\n"), "bad.obj:2: vertex 1 needs three coordinates");
}
