// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "MeshFileWriting.h"
#include "densecorr/OFFReader.h"

#include <gtest/gtest.h>

#include <chrono>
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

namespace
{
/// The message readOFF throws for `text`, or "" if it reads.
std::string offError(const std::string& text)
{
  return densecorr::testing::readError(
    text, [](std::istream& in) { densecorr::readOFF(in, "bad.off"); });
}

const char* const square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";
} // namespace

TEST(OFFReader, RoundTripsExactlyInDoublePrecision)
{
  const auto mesh = densecorr::testing::withFullPrecision(densecorr::testing::cgalMesh("bull"));
  std::istringstream in(densecorr::testing::writeOFF(mesh));
  const auto read = densecorr::readOFF(in, "bull.off");
  EXPECT_EQ(read.points, mesh.points);
  EXPECT_EQ(read.triangles, mesh.triangles);
}

TEST(OFFReader, HugeCountsInATinyFileFailAtOnce)
{
  // A few bytes whose counts made the old reader take 50 s and 7.7 GB to fail.
  const auto start = std::chrono::steady_clock::now();
  const std::string message = offError("OFF\n999999999 999999999 0\n0 0 0\n3 0 0 0\n");
  EXPECT_EQ(message,
    "bad.off:2: truncated or damaged: the header promises 999999999 vertices and "
    "999999999 faces, more than the 40 bytes of the file can hold");
  // A corner count beyond the face's line allocates nothing.
  EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"),
    "bad.off:6: face 0 lists fewer than 2000000000 corners");
  EXPECT_EQ(offError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n99999999999999999999 0 1 2\n"),
    "bad.off:6: face 0 needs at least 3 corners");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(OFFReader, HugeIndicesAreReportedAsTheyAre)
{
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 99999999999 3\n"),
    "bad.off:8: face 1 refers to vertex 99999999999 of 4");
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 -2 3\n"),
    "bad.off:8: face 1 refers to vertex -2 of 4");
}

TEST(OFFReader, NonFiniteCoordinatesNameTheVertex)
{
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
    "bad.off:5: vertex 2 has a non-finite coordinate (nan)");
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 -inf\n3 0 1 2\n3 0 2 3\n"),
    "bad.off:6: vertex 3 has a non-finite coordinate (-inf)");
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1e999 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
    "bad.off:4: vertex 1 has a non-finite coordinate (inf)");
  EXPECT_EQ(offError("OFF\n4 2 0\n0 0 0\n1 0 0\n1 x 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"),
    "bad.off:5: vertex 2 needs three coordinates");
}

TEST(OFFReader, AcceptsAByteOrderMarkAndCountsOnTheHeaderLine)
{
  for (const std::string header : {"\xEF\xBB\xBFOFF\n4 2 0\n", "OFF 4 2\n", "OFF 4 2 5\n",
         "OFF\n4 2\n", "OFF # counts follow\n\n4 2 0\n"})
  {
    const std::string text = header + square;
    std::istringstream in(text);
    const auto mesh = densecorr::readOFF(in, "square.off");
    EXPECT_EQ(mesh.vertexCount(), 4) << header;
    ASSERT_EQ(mesh.triangleCount(), 2) << header;
    EXPECT_EQ(mesh.triangles.row(1), Eigen::RowVector3i(0, 2, 3)) << header;
  }
  EXPECT_EQ(offError(std::string("OFF 4\n") + square),
    "bad.off:1: expected vertex and face counts after OFF");
  EXPECT_EQ(offError(std::string("OFF 4 2 0 1\n") + square),
    "bad.off:1: expected vertex, face and (optionally) edge counts, found '1'");
  EXPECT_EQ(offError(std::string("COFF\n4 2 0\n") + square),
    "bad.off:1: 'COFF' files are not supported: only plain OFF is");
}

TEST(OFFReader, ReadsAFileAndNamesIt)
{
  const std::string file = densecorr::testing::outputPath("square_core.off");
  densecorr::testing::writeFile(file, std::string("OFF\n4 2 0\n") + square);
  EXPECT_EQ(densecorr::readOFF(file).triangleCount(), 2);
  try
  {
    densecorr::readOFF(densecorr::testing::outputPath("no_such.off"));
    FAIL() << "a missing file read";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("no_such.off: cannot open file"), std::string::npos);
  }
}
