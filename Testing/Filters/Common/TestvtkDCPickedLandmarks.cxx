// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCPickedLandmarks.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include <vtkFieldData.h>
#include <vtkIntArray.h>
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

TEST(vtkDCPickedLandmarks, OpenPathsTravelAsTheirOwnFieldArrays)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->SetInputData(mesh);
  for (const vtkIdType id : {117, 8, 11, 70, 0, 5})
  {
    picker->AddPointId(id);
  }
  picker->AddClosedPath("L1 L2 L3");
  // A slit from L2 to L5 through L4, and a branch from L4 to L6.
  picker->AddOpenPath("L2 L4, L5");
  picker->AddOpenPath("L4 L6");
  ASSERT_EQ(errorOf(picker), "");
  EXPECT_EQ(picker->GetNumberOfOpenPaths(), 2);
  EXPECT_STREQ(picker->GetOpenPath(1), "L4 L6");
  EXPECT_STREQ(picker->GetOpenPath(2), "");
  vtkFieldData* field = picker->GetOutput()->GetFieldData();
  auto* values = vtkIntArray::SafeDownCast(field->GetArray(schema::OpenPaths));
  auto* offsets = vtkIntArray::SafeDownCast(field->GetArray(schema::OpenPathsOffsets));
  ASSERT_NE(values, nullptr);
  ASSERT_NE(offsets, nullptr);
  std::vector<int> flat, starts;
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    flat.push_back(values->GetValue(i));
  }
  for (vtkIdType i = 0; i < offsets->GetNumberOfValues(); ++i)
  {
    starts.push_back(offsets->GetValue(i));
  }
  EXPECT_EQ(flat, (std::vector<int>{1, 3, 4, 3, 5}));
  EXPECT_EQ(starts, (std::vector<int>{0, 3, 5}));
  const auto landmarks = schema::readLandmarkSet(picker->GetOutput(), "picked");
  ASSERT_EQ(landmarks.openCurves.size(), 2u);
  EXPECT_EQ(landmarks.openCurves[0].points, (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(landmarks.openCurves[1].points, (std::vector<int>{3, 5}));
  EXPECT_EQ(landmarks.openCurves[1].where, "open path 1");
  EXPECT_EQ(landmarks.closedCurves.size(), 1u);

  // Without open paths the arrays are there, empty, as the closed ones are.
  picker->ClearOpenPaths();
  ASSERT_EQ(errorOf(picker), "");
  EXPECT_EQ(
    picker->GetOutput()->GetFieldData()->GetArray(schema::OpenPaths)->GetNumberOfTuples(), 0);
  EXPECT_TRUE(schema::readLandmarkSet(picker->GetOutput(), "picked").openCurves.empty());
}

TEST(vtkDCPickedLandmarks, NamesWhatIsWrongWithAnOpenPath)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->GlobalWarningDisplayOff();
  picker->SetInputData(mesh);
  for (const vtkIdType id : {1, 2, 3, 4, 5})
  {
    picker->AddPointId(id);
  }
  picker->AddOpenPath("L1 L4");
  EXPECT_EQ(errorOf(picker),
    "vtkDCPickedLandmarks: open path 0 (\"L1 L4\"): there is no closed path: an open path (a "
    "slit) starts at a landmark on a closed path, so open paths need at least one");
  picker->AddClosedPath("L1 L2 L3");
  picker->ClearOpenPaths();
  picker->AddOpenPath("L1 tip");
  EXPECT_NE(
    errorOf(picker).find("open path 0 (\"L1 tip\"): names no landmark \"tip\""), std::string::npos)
    << errorOf(picker);
  picker->ClearOpenPaths();
  picker->AddOpenPath("L4 L5");
  EXPECT_NE(errorOf(picker).find("open path 0 (\"L4 L5\"): starts at \"L4\", which is on no "
                                 "closed path and no earlier open path"),
    std::string::npos)
    << errorOf(picker);
  picker->ClearOpenPaths();
  picker->AddOpenPath("L1 L4 L2");
  EXPECT_NE(errorOf(picker).find("entry 2, \"L2\", is on closed path 0"), std::string::npos)
    << errorOf(picker);
  picker->ClearOpenPaths();
  picker->AddOpenPath("L1");
  EXPECT_NE(errorOf(picker).find("an open path needs at least 2"), std::string::npos)
    << errorOf(picker);
}
