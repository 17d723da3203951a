// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "DenseCorrTestMaps.h"
#include "vtkDCIsopointEvaluator.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/GeodesicDistance.h"
#include "densecorr/GroundTruth.h"
#include "densecorr/SuiteGenerator.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <utility>

namespace
{
using densecorr::MeshMap;
using densecorr::TriangleMesh;

using densecorr::testing::identityMap;

double fieldValue(vtkPolyData* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, component) : std::nan("");
}

/// The bull mapped to itself, through the filter: every error is zero.
TEST(vtkDCIsopointEvaluator, IdentityMapHasZeroErrors)
{
  const TriangleMesh bull = densecorr::testing::cgalMesh("bull");
  const MeshMap map = identityMap(bull);
  densecorr::GroundTruth truth;
  for (int v = 0; v < bull.vertexCount(); ++v)
  {
    densecorr::SurfacePoint p;
    p.triangle = map.triangle[v];
    p.barycentric = map.barycentric.row(v).transpose();
    truth.truth.push_back(p);
  }
  const std::string gt = densecorr::testing::outputPath("bull_identity.gt.csv");
  densecorr::writeGroundTruth(truth, bull, gt);
  const std::string landmarks = densecorr::testing::outputPath("bull_seed.landmarks.json");
  std::ofstream(landmarks) << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [
    {"name": "nose", "source": {"vertex": 10}, "target": {"vertex": 10}},
    {"name": "tail", "source": {"face": 500, "barycentric": [0.2, 0.3, 0.5]}, "target": {"vertex": 20}}]})";

  vtkNew<vtkDCIsopointEvaluator> evaluator;
  evaluator->SetInputData(0, densecorr::vtk::schema::mappingPolyData(bull, map, "Target"));
  evaluator->SetInputData(1, densecorr::vtk::schema::mappingPolyData(bull, map, "Source"));
  evaluator->SetLandmarkFileName(landmarks.c_str());
  evaluator->SetSeedLandmark("tail");
  evaluator->SetNumberOfIsocurves(7);
  evaluator->SetGroundTruthFileName(gt.c_str());
  evaluator->Update();
  ASSERT_STREQ(evaluator->GetLastError(), "");

  vtkPolyData* sourcePoints = evaluator->GetOutput(0);
  vtkPolyData* targetPoints = evaluator->GetOutput(1);
  ASSERT_GT(sourcePoints->GetNumberOfPoints(), 300);
  EXPECT_EQ(sourcePoints->GetNumberOfVerts(), sourcePoints->GetNumberOfPoints());
  EXPECT_EQ(targetPoints->GetNumberOfPoints(), sourcePoints->GetNumberOfPoints());
  EXPECT_LT(sourcePoints->GetPointData()->GetArray("IsopointError")->GetRange()[1], 1e-12);
  EXPECT_EQ(sourcePoints->GetPointData()->GetArray("Isocurve")->GetRange()[1], 6);
  EXPECT_EQ(sourcePoints->GetFieldData()->GetArray("IsocurveLevels")->GetNumberOfTuples(), 7);
  EXPECT_LT(fieldValue(sourcePoints, "IsopointErrorMax"), 1e-12);
  EXPECT_EQ(fieldValue(sourcePoints, "GroundTruthErrorMax"), 0.0);
  EXPECT_EQ(fieldValue(sourcePoints, "GroundTruthSampleCount"), 1000);
  EXPECT_EQ(fieldValue(sourcePoints, "GroundTruthWithin", 0), 1.0);
  // The seed is the landmark's face point.
  const Eigen::Vector3d seed = densecorr::position(bull,
    []
    {
      densecorr::SurfacePoint p;
      p.triangle = 500;
      p.barycentric = Eigen::Vector3d(0.2, 0.3, 0.5);
      return p;
    }());
  EXPECT_NEAR(fieldValue(sourcePoints, "SeedPoint", 2), seed.z(), 1e-12);

  vtkPolyData* deformed = evaluator->GetOutput(2);
  ASSERT_EQ(deformed->GetNumberOfPoints(), bull.vertexCount());
  EXPECT_EQ(deformed->GetNumberOfPolys(), bull.triangleCount());
  EXPECT_NE(deformed->GetPointData()->GetArray("VertexColor"), nullptr);
  vtkPolyData* deformedSource = evaluator->GetOutput(3);
  EXPECT_NE(deformedSource->GetPointData()->GetArray("GroundTruthError"), nullptr);
  EXPECT_NE(deformedSource->GetPointData()->GetArray("SeedDistance"), nullptr);

  std::ostringstream print;
  evaluator->Print(print);
  for (const char* parameter :
    {"LandmarkFileName", "SeedLandmark: tail", "SeedVertex: -1", "NumberOfIsocurves: 7",
      "DistanceMethod: AUTOMATIC", "GroundTruthFileName", "GroundTruthSampleSize: 1000"})
  {
    EXPECT_NE(print.str().find(parameter), std::string::npos) << parameter;
  }
}

TEST(vtkDCIsopointEvaluator, MissingMapArraysAreNamed)
{
  const TriangleMesh bull = densecorr::testing::cgalMesh("eight");
  vtkNew<vtkDCIsopointEvaluator> evaluator;
  evaluator->SetInputData(
    0, densecorr::vtk::schema::mappingPolyData(bull, identityMap(bull), "Target"));
  evaluator->SetInputData(1, densecorr::vtk::toPolyData(bull));
  evaluator->SetSeedVertex(3);
  evaluator->Update();
  EXPECT_NE(std::string(evaluator->GetLastError())
              .find("target_to_source: has no point array 'SourceCellId'"),
    std::string::npos)
    << evaluator->GetLastError();
  EXPECT_EQ(evaluator->GetOutput(0)->GetNumberOfPoints(), 0);
}

TEST(vtkDCIsopointEvaluator, UnknownSeedLandmarkIsNamed)
{
  const TriangleMesh eight = densecorr::testing::cgalMesh("eight");
  const MeshMap map = identityMap(eight);
  const std::string landmarks = densecorr::testing::outputPath("eight_seed.landmarks.json");
  std::ofstream(landmarks) << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [
    {"name": "a", "source": {"vertex": 1}, "target": {"vertex": 1}}]})";
  vtkNew<vtkDCIsopointEvaluator> evaluator;
  evaluator->SetInputData(0, densecorr::vtk::schema::mappingPolyData(eight, map, "Target"));
  evaluator->SetInputData(1, densecorr::vtk::schema::mappingPolyData(eight, map, "Source"));
  evaluator->SetLandmarkFileName(landmarks.c_str());
  evaluator->SetSeedLandmark("nose");
  evaluator->Update();
  EXPECT_NE(
    std::string(evaluator->GetLastError()).find("has no landmark 'nose'"), std::string::npos)
    << evaluator->GetLastError();
}
} // namespace

namespace
{
/// The small suite, evaluated through the filter with its exact maps: the
/// ground-truth error is zero, and the isopoint error only what the two
/// tessellations' piecewise-linear interpolation leaves (Core's
/// TestIsopoints derives its bound, 2 eps_S + 3 eps_T).
TEST(vtkDCIsopointEvaluator, SuiteExactMapsHaveZeroGroundTruthError)
{
  for (const auto& c : densecorr::generateSuite(densecorr::SuiteSize::Small))
  {
    SCOPED_TRACE(c.name);
    const std::string gt = densecorr::testing::outputPath(c.name + ".gt.csv");
    const std::string landmarks = densecorr::testing::outputPath(c.name + ".landmarks.json");
    densecorr::writeGroundTruth(c.truth, c.target, gt);
    densecorr::writeLandmarks(c.landmarks, landmarks);
    vtkNew<vtkDCIsopointEvaluator> evaluator;
    evaluator->SetInputData(
      0, densecorr::vtk::schema::mappingPolyData(c.source, c.sourceToTarget, "Target"));
    evaluator->SetInputData(
      1, densecorr::vtk::schema::mappingPolyData(c.target, c.targetToSource, "Source"));
    evaluator->SetLandmarkFileName(landmarks.c_str());
    evaluator->SetGroundTruthFileName(gt.c_str());
    evaluator->Update();
    ASSERT_STREQ(evaluator->GetLastError(), "");
    vtkPolyData* summary = evaluator->GetOutput(0);
    EXPECT_LT(fieldValue(summary, "GroundTruthErrorMax"), 1e-12);
    const double scale = std::sqrt(fieldValue(summary, "SourceArea"));
    std::cout << c.name << ": " << summary->GetNumberOfPoints() << " isopoints, error mean "
              << fieldValue(summary, "IsopointErrorMean") / scale << ", max "
              << fieldValue(summary, "IsopointErrorMax") / scale << " (over sqrt(area))\n";
    EXPECT_LT(fieldValue(summary, "IsopointErrorMax") / scale, 0.01);
  }
}
} // namespace

namespace
{
/// Each DistanceMethod reaches Core as the method it names.
TEST(vtkDCIsopointEvaluator, DistanceMethodIsPassedOn)
{
  const TriangleMesh eight = densecorr::testing::cgalMesh("eight");
  const MeshMap map = identityMap(eight);
  const densecorr::SurfaceGeodesics geodesics(eight);
  densecorr::SurfacePoint seed;
  seed.vertex = 0;
  seed.triangle = map.triangle[0];
  for (const auto& [property, method] :
    {std::pair{vtkDCIsopointEvaluator::EXACT, densecorr::DistanceMethod::Exact},
      std::pair{vtkDCIsopointEvaluator::HEAT, densecorr::DistanceMethod::Heat}})
  {
    vtkNew<vtkDCIsopointEvaluator> evaluator;
    evaluator->SetInputData(0, densecorr::vtk::schema::mappingPolyData(eight, map, "Target"));
    evaluator->SetInputData(1, densecorr::vtk::schema::mappingPolyData(eight, map, "Source"));
    evaluator->SetDistanceMethod(property);
    evaluator->Update();
    ASSERT_STREQ(evaluator->GetLastError(), "");
    const Eigen::VectorXd expected = geodesics.distancesFrom(seed, method);
    vtkDataArray* distance = evaluator->GetOutput(3)->GetPointData()->GetArray("SeedDistance");
    for (int v = 0; v < eight.vertexCount(); ++v)
    {
      ASSERT_EQ(distance->GetComponent(v, 0), expected[v]) << "method " << property;
    }
  }
}
} // namespace
