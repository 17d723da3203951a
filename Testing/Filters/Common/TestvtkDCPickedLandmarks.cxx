// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCPickedLandmarks.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

namespace
{
namespace schema = densecorr::vtk::schema;

std::string errorOf(vtkDCPickedLandmarks* picker)
{
  picker->Update();
  return picker->GetLastError();
}
} // namespace

TEST(vtkDCPickedLandmarks, NamesPickedPointsInPickOrder)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->SetInputData(mesh);
  for (const vtkIdType id : {117, 8, 11, 70})
  {
    picker->AddPointId(id);
  }
  picker->AddLandmarkName("c");
  picker->AddLandmarkName("a");
  picker->AddClosedPath("a, L3 c");
  ASSERT_EQ(errorOf(picker), "");
  const auto landmarks = schema::readLandmarkSet(picker->GetOutput(), "picked");
  ASSERT_EQ(landmarks.points.size(), 4u);
  EXPECT_EQ(landmarks.points[0].label, "c");
  EXPECT_EQ(landmarks.points[1].label, "a");
  EXPECT_EQ(landmarks.points[3].label, "L4");
  double vertex[3];
  mesh->GetPoint(117, vertex);
  EXPECT_EQ(landmarks.points[0].position, Eigen::Vector3d(vertex[0], vertex[1], vertex[2]));
  ASSERT_EQ(landmarks.closedCurves.size(), 1u);
  EXPECT_EQ(landmarks.closedCurves[0].points, (std::vector<int>{1, 2, 0}));
}

TEST(vtkDCPickedLandmarks, TakesEveryPointOfAnExtractedSelection)
{
  vtkNew<vtkPolyData> selected;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 1);
  points->InsertNextPoint(1, 0, 0);
  selected->SetPoints(points);
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->SetInputData(selected);
  ASSERT_EQ(errorOf(picker), "");
  const auto landmarks = schema::readLandmarkSet(picker->GetOutput(), "picked");
  ASSERT_EQ(landmarks.points.size(), 2u);
  EXPECT_EQ(landmarks.points[1].label, "L2");
  EXPECT_EQ(landmarks.points[1].position, Eigen::Vector3d(1, 0, 0));
}

TEST(vtkDCPickedLandmarks, NamesWhatIsWrong)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->GlobalWarningDisplayOff();
  picker->SetInputData(mesh);
  picker->AddPointId(5);
  picker->AddPointId(100000);
  EXPECT_NE(errorOf(picker).find("point id 100000 (landmark 2)"), std::string::npos);
  picker->ClearPointIds();
  for (const vtkIdType id : {1, 2, 3})
  {
    picker->AddPointId(id);
  }
  picker->AddLandmarkName("nose");
  picker->AddLandmarkName("nose");
  EXPECT_NE(errorOf(picker).find("\"nose\" is repeated"), std::string::npos) << errorOf(picker);
  picker->ClearLandmarkNames();
  picker->AddClosedPath("L1 L2 chin");
  EXPECT_NE(errorOf(picker).find("names no landmark \"chin\""), std::string::npos);
  picker->ClearClosedPaths();
  picker->AddClosedPath("L1 L2");
  EXPECT_NE(errorOf(picker).find("at least 3"), std::string::npos) << errorOf(picker);
  picker->ClearClosedPaths();
  picker->AddClosedPath("L1 L2 L1");
  EXPECT_NE(errorOf(picker).find("twice"), std::string::npos) << errorOf(picker);
}
