// SPDX-License-Identifier: GPL-3.0-or-later
// readTexturedOBJ: an OBJ's `vt` held one per vertex where its faces give
// each vertex one, and why not where they do not (a texture seam).
#include "DenseCorrTestData.h"
#include "MeshFileWriting.h"
#include "densecorr/OBJReader.h"

#include <gtest/gtest.h>

#include <sstream>

namespace
{
densecorr::TexturedOBJ read(const std::string& text)
{
  std::istringstream in(text);
  return densecorr::readTexturedOBJ(in, "uv.obj");
}

densecorr::TriangleMesh readGeometry(const std::string& text)
{
  std::istringstream in(text);
  return densecorr::readOBJ(in, "uv.obj");
}

// A unit square of two triangles, v 1..4 at (0,0), (1,0), (1,1), (0,1).
const char* const square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
} // namespace

TEST(OBJTextureCoordinates, OneVtPerVertexBecomesThatVertexsCoordinates)
{
  // The vt indices differ from the v indices, vt 5 repeats vt 2's values
  // (not a seam), one face names its vt relative (-1 the latest), and vt 4
  // has a w, which is no part of (u, v).
  const std::string text = std::string(square) +
    "vt 0.5 0.5\nvt 0.25 0\nvt 1 0.75\nvt 0 1 0.5\nvt 0.25 0\n"
    "f 1/4 2/2 3/3\nf 1/-2 3/3 4/1\nf 2/5 3/3 4/1\n";
  const auto obj = read(text);
  EXPECT_EQ(obj.textureCoordinates.problem, "");
  ASSERT_EQ(obj.textureCoordinates.perVertex.rows(), 4);
  Eigen::Matrix<double, 4, 2> expected;
  expected << 0, 1, 0.25, 0, 1, 0.75, 0.5, 0.5;
  EXPECT_EQ(obj.textureCoordinates.perVertex, expected);
  // The geometry is readOBJ's, to the bit.
  const auto geometry = readGeometry(text);
  EXPECT_EQ(obj.mesh.points, geometry.points);
  EXPECT_EQ(obj.mesh.triangles, geometry.triangles);
}

TEST(OBJTextureCoordinates, VtAfterTheFacesAndUnusedVerticesAndOnlyU)
{
  // vt may follow the faces that name them; a vt of one number has v = 0;
  // vertex 4 (0-based), in no face, gets (0, 0).
  const auto obj = read(std::string(square) +
    "v 9 9 9\nf 1/1/1 2/2/1 3/3/1 4/4/1\nvn 0 0 1\nvt 0\nvt 1\nvt 1 1\nvt 0 1\n");
  EXPECT_EQ(obj.textureCoordinates.problem, "");
  ASSERT_EQ(obj.textureCoordinates.perVertex.rows(), 5);
  Eigen::Matrix<double, 5, 2> expected;
  expected << 0, 0, 1, 0, 1, 1, 0, 1, 0, 0;
  EXPECT_EQ(obj.textureCoordinates.perVertex, expected);
  EXPECT_EQ(obj.mesh.triangleCount(), 2);
}

TEST(OBJTextureCoordinates, ASeamNamesTheVertexBothVtAndBothLines)
{
  const auto obj = read(std::string(square) +
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.1 0\nf 1/1 2/2 3/3\nf 1/5 3/3 4/4\n");
  EXPECT_EQ(obj.textureCoordinates.perVertex.rows(), 0);
  EXPECT_EQ(obj.textureCoordinates.problem,
    "uv.obj:11: vertex 0 has two texture coordinates, vt 5 (0.1, 0) here and vt 1 (0, 0) on "
    "line 10: a texture seam, which texture coordinates held one per vertex cannot represent");
  // The mesh is read all the same: a seam does not spoil the geometry.
  EXPECT_EQ(obj.mesh.triangleCount(), 2);
}

TEST(OBJTextureCoordinates, CornersWithoutVtOrWithBadOnesSayWhy)
{
  const std::string vt = "vt 0 0\nvt 1 0\nvt 1 1\n";
  EXPECT_EQ(
    read(std::string(square) + vt + "f 1/1 2/2 3/3\nf 1 3//1 4\n").textureCoordinates.problem,
    "uv.obj:9: face 1 gives vertex 0 no texture coordinate, where other faces give theirs");
  EXPECT_EQ(read(std::string(square) + vt + "f 1/1 2/2 3/7\n").textureCoordinates.problem,
    "uv.obj:8: face 0 refers to texture coordinate 7 (1-based) of 3");
  EXPECT_EQ(read(std::string(square) + vt + "f 1/1 2/2 3/-4\n").textureCoordinates.problem,
    "uv.obj:8: face 0 refers to texture coordinate -4 (relative) with only 3 before it");
  EXPECT_EQ(read(std::string(square) + vt + "f 1/1 2/2 3/0\n").textureCoordinates.problem,
    "uv.obj:8: face 0 refers to texture coordinate 0, which is none (1-based, or negative "
    "counting back)");
  EXPECT_EQ(read(std::string(square) + "vt 0 0\nvt 1 x\nvt 1 1\nf 1/1 2/2 3/3\n")
              .textureCoordinates.problem,
    "uv.obj:6: 'vt 1 x' is not a texture coordinate (u [v [w]], finite numbers)");
  EXPECT_EQ(read(std::string(square) + "vt 0 0\nvt 1 0 0 1\nvt nan 1\nf 1/1 2/2 3/3\n")
              .textureCoordinates.problem,
    "uv.obj:6: 'vt 1 0 0 1' is not a texture coordinate (u [v [w]], finite numbers)");
}

TEST(OBJTextureCoordinates, FilesWhoseFacesNameNoVtHaveNoneAndNoProblem)
{
  for (const std::string text :
    {std::string(square) + "f 1 2 3\n", std::string(square) + "vt 0 0\nvt x\nf 1//1 2//1 3//1\n"})
  {
    const auto obj = read(text);
    EXPECT_EQ(obj.textureCoordinates.perVertex.rows(), 0) << text;
    EXPECT_EQ(obj.textureCoordinates.problem, "") << text;
  }
  // Without textures asked for, a bad vt line is ignored as it always was.
  EXPECT_EQ(
    readGeometry(std::string(square) + "vt x\nvt 1 2 3 4 5\nf 1/1 2/2 3/9\n").triangleCount(), 1);
}

TEST(OBJTextureCoordinates, TheGeometryIsReadOBJsOnARealMesh)
{
  // The decorated bull names vt 1, 2, 3 by corner, whatever the vertex: a
  // seam almost everywhere, and its geometry exactly readOBJ's.
  const auto mesh = densecorr::testing::cgalMesh("bull");
  const std::string text = densecorr::testing::writeOBJ(mesh, true);
  const auto obj = read(text);
  EXPECT_EQ(obj.mesh.points, mesh.points);
  EXPECT_EQ(obj.mesh.triangles, mesh.triangles);
  EXPECT_EQ(obj.textureCoordinates.perVertex.rows(), 0);
  EXPECT_NE(obj.textureCoordinates.problem.find("a texture seam"), std::string::npos)
    << obj.textureCoordinates.problem;
}

TEST(OBJTextureCoordinates, ReadsAFileAndNamesIt)
{
  const std::string file = densecorr::testing::outputPath("uv_square.obj");
  densecorr::testing::writeFile(
    file, std::string(square) + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
  const auto obj = densecorr::readTexturedOBJ(file);
  ASSERT_EQ(obj.textureCoordinates.perVertex.rows(), 4);
  EXPECT_EQ(obj.textureCoordinates.perVertex.row(2), Eigen::RowVector2d(1, 1));
  densecorr::testing::writeFile(
    file, std::string(square) + "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/2 3/3 4/4\n");
  EXPECT_EQ(
    densecorr::readTexturedOBJ(file).textureCoordinates.problem.rfind(file + ":10: ", 0), 0u);
}
