// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/GroundTruth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
using densecorr::GroundTruth;
using densecorr::SurfacePoint;

/// Vertex v of mesh as a point on one of its triangles.
SurfacePoint onTriangle(const densecorr::TriangleMesh& mesh, int v)
{
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.triangles(f, k) == v)
      {
        SurfacePoint p;
        p.triangle = f;
        p.barycentric = Eigen::Vector3d::Unit(k);
        return p;
      }
    }
  }
  return {};
}

GroundTruth identityTruth(const densecorr::TriangleMesh& mesh)
{
  GroundTruth truth;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    truth.truth.push_back(onTriangle(mesh, v));
  }
  return truth;
}

std::string errorOf(const std::string& text, int rows, const densecorr::TriangleMesh& target)
{
  try
  {
    densecorr::parseGroundTruth(text, "gt.csv", rows, target);
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "no error";
}

TEST(GroundTruth, FileRoundTrips)
{
  const auto mesh = densecorr::testing::grid(3, 3, 1.0);
  GroundTruth truth = identityTruth(mesh);
  truth.truth[5].triangle = 7;
  truth.truth[5].barycentric = Eigen::Vector3d(0.1, 0.2, 0.7);
  truth.truth[6] = SurfacePoint();
  truth.truth[6].barycentric.setZero();
  const std::string file = densecorr::testing::outputPath("roundtrip.gt.csv");
  densecorr::writeGroundTruth(truth, mesh, file);
  const GroundTruth back = densecorr::readGroundTruth(file, mesh.vertexCount(), mesh);
  ASSERT_EQ(back.truth.size(), truth.truth.size());
  for (std::size_t v = 0; v < truth.truth.size(); ++v)
  {
    EXPECT_EQ(back.truth[v].triangle, truth.truth[v].triangle);
    EXPECT_EQ(back.truth[v].barycentric, truth.truth[v].barycentric) << "row " << v;
  }
}

TEST(GroundTruth, ErrorsNameTheFileAndLine)
{
  const auto mesh = densecorr::testing::grid(1, 1, 1.0);
  const std::string header = "target_cell,b0,b1,b2\n";
  EXPECT_NE(
    errorOf("cell,a,b,c\n", 1, mesh).find("gt.csv:1: expected the header"), std::string::npos);
  EXPECT_NE(errorOf(header + "0,1,0,0\n", 2, mesh)
              .find("has 1 rows, expected one per source "
                    "vertex (2)"),
    std::string::npos);
  EXPECT_NE(errorOf(header + "0,1,0,0\n0,0.5,0.4,0\n", 2, mesh).find("gt.csv:3: weights sum to"),
    std::string::npos);
  EXPECT_NE(errorOf(header + "0,1.5,-0.5,0\n", 1, mesh).find("gt.csv:2: weights must each be in"),
    std::string::npos);
  EXPECT_NE(errorOf(header + "2,1,0,0\n", 1, mesh)
              .find("gt.csv:2: target_cell 2 is not a "
                    "triangle"),
    std::string::npos);
  EXPECT_NE(
    errorOf(header + "0,1,0\n", 1, mesh).find("gt.csv:2: expected 4 fields"), std::string::npos);
  EXPECT_NE(errorOf(header + "x,1,0,0\n", 1, mesh).find("target_cell 'x' is not an integer"),
    std::string::npos);
  EXPECT_NE(
    errorOf(header + "0,1,0,zero\n", 1, mesh).find("b2 'zero' is not a number"), std::string::npos);
  EXPECT_EQ(errorOf(header + "-1,0,0,0\r\n1,0,0,1\n\n", 2, mesh), "no error");
}

TEST(GroundTruth, IdentityMapHasZeroError)
{
  const auto mesh = densecorr::testing::cgalMesh("eight");
  const GroundTruth truth = identityTruth(mesh);
  const auto result = densecorr::evaluateGroundTruth(mesh, truth.truth, truth);
  EXPECT_EQ(result.statistics.count, mesh.vertexCount());
  EXPECT_EQ(result.statistics.max, 0.0);
  EXPECT_EQ(result.statistics.fractionWithin(0.025), 1.0);
}

/// Mapping each vertex to a neighbour is off by that edge, a geodesic.
TEST(GroundTruth, NeighbourMapIsOffByTheEdge)
{
  const auto mesh = densecorr::testing::torus(1.0, 0.4, 24, 12);
  const GroundTruth truth = identityTruth(mesh);
  std::vector<SurfacePoint> mapped;
  Eigen::VectorXd expected(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    // The next vertex round the axis, (i + 1, j): an edge of the torus.
    const int next = (v + 12) % mesh.vertexCount();
    mapped.push_back(onTriangle(mesh, next));
    expected[v] = (mesh.points.row(next) - mesh.points.row(v)).norm();
  }
  densecorr::GroundTruthOptions options;
  options.sampleSize = 40;
  const auto result = densecorr::evaluateGroundTruth(mesh, mapped, truth, options);
  ASSERT_EQ(result.sample.size(), 40u);
  const double scale = std::sqrt(densecorr::testing::surfaceArea(mesh));
  for (std::size_t i = 0; i < result.sample.size(); ++i)
  {
    EXPECT_NEAR(result.errors[i] * scale, expected[result.sample[i]], 1e-9);
  }
  // The sample is reproducible.
  EXPECT_EQ(densecorr::evaluateGroundTruth(mesh, mapped, truth, options).sample, result.sample);
}

TEST(ErrorStatistics, Percentiles)
{
  Eigen::VectorXd errors(10);
  errors << 0.09, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.5;
  const auto s = densecorr::summarizeErrors(errors);
  EXPECT_NEAR(s.mean, 0.095, 1e-12);
  EXPECT_NEAR(s.median, 0.055, 1e-12);
  EXPECT_EQ(s.p90, 0.09);
  EXPECT_EQ(s.max, 0.5);
  EXPECT_EQ(s.fractionWithin(0.025), 0.2);
  EXPECT_EQ(s.fractionWithin(0.05), 0.5);
  EXPECT_EQ(densecorr::summarizeErrors(Eigen::VectorXd()).count, 0);
}
} // namespace
