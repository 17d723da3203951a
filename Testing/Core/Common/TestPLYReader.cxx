// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "MeshFileWriting.h"
#include "densecorr/PLYReader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <sstream>

namespace
{
using densecorr::testing::PLYFormat;

/// The message readPLY throws for `text`, or "" if it reads.
std::string plyError(const std::string& text, const std::string& name = "bad.ply")
{
  return densecorr::testing::readError(
    text, [&](std::istream& in) { densecorr::readPLY(in, name); });
}

const char* const cubeHeader = "ply\nformat ascii 1.0\nelement vertex 4\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 2\nproperty list uchar int vertex_indices\n"
                               "end_header\n";
const char* const cubeVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";

/// A binary little-endian PLY of the 4-point square with its two triangles.
std::string binarySquare()
{
  densecorr::TriangleMesh mesh;
  mesh.points.resize(4, 3);
  mesh.points << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  return densecorr::testing::writePLY(mesh, PLYFormat::BinaryLittleEndian);
}
} // namespace

TEST(PLYReader, RoundTripsEveryFormatExactlyInDoublePrecision)
{
  const auto mesh = densecorr::testing::withFullPrecision(densecorr::testing::cgalMesh("bull"));
  for (const auto format :
    {PLYFormat::Ascii, PLYFormat::BinaryLittleEndian, PLYFormat::BinaryBigEndian})
  {
    std::istringstream in(densecorr::testing::writePLY(mesh, format));
    const auto read = densecorr::readPLY(in, "bull.ply");
    ASSERT_EQ(read.vertexCount(), mesh.vertexCount()) << static_cast<int>(format);
    // Exactly: vtkPLYReader kept float32, which loses these bits.
    EXPECT_EQ(read.points, mesh.points) << static_cast<int>(format);
    EXPECT_EQ(read.triangles, mesh.triangles) << static_cast<int>(format);
  }
}

TEST(PLYReader, ReadsAFileByName)
{
  const auto mesh = densecorr::testing::cgalMesh("sphere");
  const std::string file = densecorr::testing::outputPath("sphere_core.ply");
  densecorr::testing::writeFile(
    file, densecorr::testing::writePLY(mesh, PLYFormat::BinaryBigEndian));
  const auto read = densecorr::readPLY(file);
  EXPECT_EQ(read.points, mesh.points);
  EXPECT_EQ(read.triangles, mesh.triangles);
}

TEST(PLYReader, ReadsCoordinatesOfEveryScalarType)
{
  // x, y, z of integer types, vertex_index as the list name, uint counts.
  for (const char* type : {"char", "int8", "uchar", "uint8", "short", "int16", "ushort", "uint16",
         "int", "int32", "uint", "uint32", "float", "float32", "double", "float64"})
  {
    const std::string t = type;
    const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty " + t +
      " x\nproperty " + t + " y\nproperty " + t +
      " z\nelement face 1\nproperty list uint16 uint vertex_index\nend_header\n"
      "0 0 0\n1 0 2\n0 1 3\n3 0 1 2\n";
    std::istringstream in(text);
    const auto read = densecorr::readPLY(in, t + ".ply");
    ASSERT_EQ(read.vertexCount(), 3) << t;
    EXPECT_EQ(read.points.row(2), Eigen::RowVector3d(0, 1, 3)) << t;
    EXPECT_EQ(read.triangles.row(0), Eigen::RowVector3i(0, 1, 2)) << t;
  }
  // Binary signed and unsigned 8-bit values keep their signs.
  std::string binary = "ply\nformat binary_big_endian 1.0\nelement vertex 1\n"
                       "property char x\nproperty uchar y\nproperty short z\nend_header\n";
  binary += std::string("\xFE\xFE\xFF\xFD", 4);
  std::istringstream in(binary);
  const auto read = densecorr::readPLY(in, "signs.ply");
  EXPECT_EQ(read.points.row(0), Eigen::RowVector3d(-2, 254, -3));
}

TEST(PLYReader, FansPolygonsFromTheirFirstCornerInOrder)
{
  std::istringstream in("ply\nformat ascii 1.0\ncomment a pentagon and a triangle\n"
                        "element vertex 6\nproperty double x\nproperty double y\n"
                        "property double z\nelement face 2\n"
                        "property list uchar int vertex_indices\nend_header\n"
                        "0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 5 5\n5 0 1 2 3 4\n3 0 4 5\n");
  const auto mesh = densecorr::readPLY(in, "pentagon.ply");
  ASSERT_EQ(mesh.triangleCount(), 4);
  EXPECT_EQ(mesh.triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh.triangles.row(2), Eigen::RowVector3i(0, 3, 4));
  EXPECT_EQ(mesh.triangles.row(3), Eigen::RowVector3i(0, 4, 5));
}

TEST(PLYReader, TruncatedBinaryFileSaysHowFarItGot)
{
  // Crashed vtkPLYReader (double free).
  const std::string whole = binarySquare();
  // The square's vertices take 25 bytes each, its faces 27, its edges 13:
  // cut inside the second face.
  const std::size_t dataStart = whole.find("end_header\n") + 11;
  const std::string message = plyError(whole.substr(0, dataStart + 4 * 25 + 27 + 10));
  EXPECT_NE(message.find("bad.ply: truncated"), std::string::npos) << message;
  // Cut inside the faces: the size check up front or the read says so.
  const std::string early = plyError(whole.substr(0, dataStart + 4 * 25 + 10));
  EXPECT_EQ(early.rfind("bad.ply: truncated", 0), 0u) << early;
}

TEST(PLYReader, TruncatedFileNamesTheFacesExpectedAndRead)
{
  // Enough bytes for the size check (an ascii value takes at least 2), not
  // for the faces' lines.
  const std::string text = std::string(cubeHeader) + cubeVertices + "3 0 1 2       \n";
  EXPECT_EQ(plyError(text), "bad.ply: truncated: expected 2 faces, the file ends after 1");
  // In binary: a corner list that runs past the end.
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                       "property uchar x\nproperty uchar y\nproperty uchar z\n"
                       "element face 2\nproperty list uchar uchar vertex_indices\nend_header\n";
  binary +=
    std::string("\0\0\0\1\0\0\0\1\0", 9) + std::string("\3\0\1\2", 4) + std::string("\3\0\1", 3);
  EXPECT_EQ(plyError(binary),
    "bad.ply: truncated: face 1 claims 3 corners, the file ends after "
    "2 more indices");
}

TEST(PLYReader, HeaderWithoutDataFails)
{
  // Crashed vtkPLYReader (double free).
  const std::string message = plyError(cubeHeader);
  EXPECT_EQ(message.rfind("bad.ply: truncated", 0), 0u) << message;
  EXPECT_NE(message.find("4 vertices and 2 faces"), std::string::npos) << message;
  const std::string binary =
    plyError(binarySquare().substr(0, binarySquare().find("end_header") + 11));
  EXPECT_EQ(binary.rfind("bad.ply: truncated", 0), 0u) << binary;
  EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 3\n"),
    "bad.ply: truncated: the PLY header has no end_header");
  EXPECT_EQ(plyError(""), "bad.ply:1: not a PLY file: it does not begin with 'ply'");
}

TEST(PLYReader, OutOfRangeIndicesNameTheFaceAndTheIndex)
{
  // Crashed vtkPLYReader (SIGSEGV).
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 1 2\n3 0 2 4000000\n"),
    "bad.ply:15: face 1 refers to vertex 4000000 of 4");
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 -1 2\n3 0 2 3\n"),
    "bad.ply:14: face 0 refers to vertex -1 of 4");
  std::string binary = binarySquare();
  const std::size_t corner = binary.find("end_header\n") + 11 + 4 * 25 + 27 + 1 + 8;
  binary[corner] = '\x7F'; // the last corner of face 1 becomes 127
  EXPECT_EQ(plyError(binary), "bad.ply: face 1 refers to vertex 127 of 4");
}

TEST(PLYReader, HugeCountsInATinyFileFailAtOnce)
{
  const auto start = std::chrono::steady_clock::now();
  for (const std::string format : {"ascii", "binary_little_endian"})
  {
    const std::string message = plyError("ply\nformat " + format +
      " 1.0\nelement vertex 2000000000\nproperty double x\nproperty double y\n"
      "property double z\nelement face 4000000000\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0\n");
    EXPECT_EQ(message.rfind("bad.ply: truncated or damaged: the header promises 2000000000 "
                            "vertices and 4000000000 faces",
                0),
      0u)
      << message;
  }
  EXPECT_NE(plyError("ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\n"
                     "property float y\nproperty float z\nend_header\n")
              .find("more vertices (99999999999) than densecorr can index"),
    std::string::npos);
  // A huge skipped element or list fails as fast.
  EXPECT_NE(plyError("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                     "property float y\nproperty float z\nelement junk 1\n"
                     "property list uint int stuff\nend_header\n\xFF\xFF\xFF\x7F")
              .find("junk 0: its list stuff claims 2147483647 values"),
    std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(PLYReader, NonFiniteCoordinatesNameTheVertex)
{
  EXPECT_EQ(plyError(std::string(cubeHeader) + "0 0 0\n1 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
    "bad.ply:12: vertex 2 has a non-finite coordinate (nan)");
  EXPECT_EQ(plyError(std::string(cubeHeader) + "0 0 0\n1 0 -inf\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
    "bad.ply:11: vertex 1 has a non-finite coordinate (-inf)");
  std::string binary = binarySquare();
  const std::size_t x3 = binary.find("end_header\n") + 11 + 3 * 25;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&binary[x3], &nan, 8);
  EXPECT_EQ(plyError(binary), "bad.ply: vertex 3 has a non-finite coordinate (nan)");
}

TEST(PLYReader, CornerListsBelowThreeOrBeyondTheLineFail)
{
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 1 2\n2 0 2\n"),
    "bad.ply:15: face 1 has 2 corners, at least 3 are needed");
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 1 2\n200 0 2 3\n"),
    "bad.ply:15: face 1: its list vertex_indices claims 200 values, the line has 3");
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 1 2\n3 0 2 3 9\n"),
    "bad.ply:15: face 1 has more values than the header declares");
  EXPECT_EQ(plyError(std::string(cubeHeader) + cubeVertices + "3 0 1 2\n3 0 2 3\n3 1 2 3\n"),
    "bad.ply:16: trailing data after the last element the header declares");
}

TEST(PLYReader, HeaderErrorsNameTheLine)
{
  EXPECT_EQ(plyError("ply\nformat binary_middle_endian 1.0\nend_header\n"),
    "bad.ply:2: unknown PLY format 'binary_middle_endian'");
  EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"),
    "bad.ply:4: unknown property type in 'property float128 x'");
  EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
    "bad.ply: element vertex lacks one of the properties x, y, z");
  EXPECT_EQ(plyError("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
    "bad.ply:3: expected 'element NAME COUNT' with a non-negative count");
}
