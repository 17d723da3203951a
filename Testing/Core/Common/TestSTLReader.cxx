// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "MeshFileWriting.h"
#include "densecorr/STLReader.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <sstream>

namespace
{
std::string stlError(const std::string& text)
{
  return densecorr::testing::readError(
    text, [](std::istream& in) { densecorr::readSTL(in, "bad.stl"); });
}

/// The bull with coordinates a binary STL holds exactly (float).
densecorr::TriangleMesh floatBull()
{
  auto mesh = densecorr::testing::cgalMesh("bull");
  mesh.points = mesh.points.cast<float>().cast<double>();
  return mesh;
}

const char* const asciiSquare = "solid square\n"
                                "facet normal 0 0 1\n outer loop\n"
                                "  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n"
                                " endloop\nendfacet\n"
                                "facet normal 0 0 1\n outer loop\n"
                                "  vertex 0 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n"
                                " endloop\nendfacet\n"
                                "endsolid square\n";
} // namespace

TEST(STLReader, BinaryRoundTripMergesCornersInOrderOfFirstAppearance)
{
  const auto mesh = floatBull();
  const auto expected = densecorr::testing::asFirstAppearance(mesh);
  std::istringstream in(densecorr::testing::writeBinarySTL(mesh));
  const auto read = densecorr::readSTL(in, "bull.stl");
  EXPECT_EQ(read.vertexCount(), mesh.vertexCount());
  EXPECT_EQ(read.points, expected.points);
  EXPECT_EQ(read.triangles, expected.triangles);
}

TEST(STLReader, AsciiRoundTripKeepsDoublePrecision)
{
  const auto mesh = densecorr::testing::withFullPrecision(densecorr::testing::cgalMesh("bull"));
  const auto expected = densecorr::testing::asFirstAppearance(mesh);
  const std::string file = densecorr::testing::outputPath("bull_core_ascii.stl");
  densecorr::testing::writeFile(file, densecorr::testing::writeAsciiSTL(mesh));
  const auto read = densecorr::readSTL(file);
  EXPECT_EQ(read.points, expected.points);
  EXPECT_EQ(read.triangles, expected.triangles);
}

TEST(STLReader, BinaryHeaderMayBeginWithSolid)
{
  const auto mesh = floatBull();
  std::istringstream in(densecorr::testing::writeBinarySTL(mesh, "solid bull, but binary"));
  const auto read = densecorr::readSTL(in, "bull.stl");
  EXPECT_EQ(read.triangles, densecorr::testing::asFirstAppearance(mesh).triangles);
}

TEST(STLReader, DropsTrianglesWhoseMergedCornersCoincideAsVTKDid)
{
  std::string text = asciiSquare;
  text.insert(text.find("endsolid"),
    "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex -0 0 0\n"
    "vertex 5 5 5\nendloop\nendfacet\n");
  std::istringstream in(text);
  const auto read = densecorr::readSTL(in, "square.stl");
  // -0 and 0 are one point; the third triangle is degenerate and dropped,
  // its new corner stays a point (vtkMergePoints inserts before the check).
  EXPECT_EQ(read.vertexCount(), 5);
  ASSERT_EQ(read.triangleCount(), 2);
  EXPECT_EQ(read.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(read.points.row(3), Eigen::RowVector3d(0, 1, 0));
}

TEST(STLReader, TruncatedBinaryFileNamesTheCounts)
{
  // vtkSTLReader's result of this was a "non-manifold" mesh.
  const std::string whole = densecorr::testing::writeBinarySTL(floatBull());
  EXPECT_EQ(stlError(whole.substr(0, whole.size() - 30)),
    "bad.stl: truncated: the binary STL header promises 12396 triangles (619884 bytes), the file "
    "has 619854 bytes, room for 12395");
  EXPECT_EQ(stlError(whole + "xyz"),
    "bad.stl: trailing bytes: the binary STL header promises "
    "12396 triangles (619884 bytes), the file has 619887 bytes");
  EXPECT_EQ(stlError(whole.substr(0, 50)),
    "bad.stl: truncated: a binary STL needs at least 84 bytes, the file has 50 (and it is not an "
    "ascii STL: it does not begin with 'solid')");
  // A binary header beginning with "solid", truncated: still reported as binary.
  const std::string solid = densecorr::testing::writeBinarySTL(floatBull(), "solid");
  EXPECT_EQ(stlError(solid.substr(0, 1000)).rfind("bad.stl: truncated: the binary STL", 0), 0u);
}

TEST(STLReader, NonFiniteCoordinatesNameTheTriangle)
{
  std::string binary = densecorr::testing::writeBinarySTL(floatBull());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&binary[84 + 7 * 50 + 12 + 4], &nan, 4);
  EXPECT_EQ(stlError(binary), "bad.stl: triangle 7 has a non-finite coordinate (nan)");
  std::string ascii = asciiSquare;
  ascii.replace(ascii.find("vertex 0 1 0"), 12, "vertex 0 inf 0");
  EXPECT_EQ(stlError(ascii), "bad.stl:13: facet 1 has a non-finite coordinate (inf)");
}

TEST(STLReader, MalformedAsciiNamesTheLine)
{
  const std::string text = asciiSquare;
  EXPECT_EQ(stlError(text.substr(0, text.find("endsolid"))),
    "bad.stl: truncated: the file ends after 2 facets, while expecting 'facet' or 'endsolid'");
  EXPECT_EQ(stlError(text.substr(0, text.find(" endloop"))),
    "bad.stl: truncated: the file ends after 0 facets, while expecting 'endloop'");
  std::string four = text;
  four.insert(four.find(" endloop"), "  vertex 2 2 2\n");
  EXPECT_EQ(stlError(four), "bad.stl:7: expected 'endloop' after three vertices, found 'vertex'");
  std::string two = text;
  two.replace(two.find("vertex 1 0 0"), 12, "vertex 1 0");
  EXPECT_EQ(stlError(two), "bad.stl:5: facet 0: a vertex needs three coordinates");
  // Several solids in one file, keywords in any case.
  std::istringstream in(text +
    "SOLID again\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 1\n"
    "VERTEX 1 0 1\nVERTEX 1 1 1\nENDLOOP\nENDFACET\nENDSOLID\n");
  EXPECT_EQ(densecorr::readSTL(in, "two.stl").triangleCount(), 3);
}
