// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCLandmarkWriter.h"
#include "vtkDCPickedLandmarks.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"

#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{
vtkSmartPointer<vtkPolyData> picked(const std::string& meshName, const std::vector<vtkIdType>& ids,
  const char* closedPath, const std::vector<const char*>& openPaths = {})
{
  vtkNew<vtkDCPickedLandmarks> picker;
  picker->SetInputData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath(meshName)));
  for (const vtkIdType id : ids)
  {
    picker->AddPointId(id);
  }
  if (closedPath)
  {
    picker->AddClosedPath(closedPath);
  }
  for (const char* path : openPaths)
  {
    picker->AddOpenPath(path);
  }
  picker->Update();
  EXPECT_STREQ(picker->GetLastError(), "");
  return picker->GetOutput();
}

std::string contents(const std::string& fileName)
{
  std::ifstream in(fileName);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}
} // namespace

TEST(vtkDCLandmarkWriter, WritesAPairThatReadsBackWithTheTargetTakingTheSourcesPath)
{
  const std::string fileName = densecorr::testing::outputPath("picked.landmarks.json");
  vtkNew<vtkDCLandmarkWriter> writer;
  writer->SetInputData(0, picked("sphere", {8, 11, 117, 0}, "L1 L2 L3 L4"));
  writer->SetInputData(1, picked("ellipsoid", {8, 11, 117, 0}, nullptr));
  writer->SetFileName(fileName.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_STREQ(writer->GetLastError(), "");
  const auto file = densecorr::readLandmarks(fileName);
  ASSERT_EQ(file.landmarks.size(), 4u);
  ASSERT_EQ(file.closedPaths.size(), 1u);
  EXPECT_EQ(file.closedPaths[0], (std::vector<int>{0, 1, 2, 3}));
  const auto ellipsoid = densecorr::testing::cgalMesh("ellipsoid");
  EXPECT_EQ(file.landmarks[2].target.point, ellipsoid.points.row(117).transpose());
}

TEST(vtkDCLandmarkWriter, LeavesTheFileAsItWasOnError)
{
  const std::string fileName = densecorr::testing::outputPath("kept.landmarks.json");
  std::ofstream(fileName) << "the user's file\n";
  vtkNew<vtkDCLandmarkWriter> writer;
  writer->GlobalWarningDisplayOff();
  writer->SetInputData(0, picked("sphere", {8, 11, 117}, nullptr));
  writer->SetInputData(1, picked("ellipsoid", {8, 11}, nullptr));
  writer->SetFileName(fileName.c_str());
  writer->Write();
  const std::string message = writer->GetLastError();
  EXPECT_NE(message.find("has no landmark \"L3\""), std::string::npos) << message;
  EXPECT_EQ(contents(fileName), "the user's file\n");
}

TEST(vtkDCLandmarkWriter, WritesOneMeshsLandmarksAs3DSlicerMarkupsOrCsv)
{
  const auto sphere = picked("sphere", {8, 11, 117, 0, 70}, "L2 L3 L4");
  for (const std::string name : {"picked.mrk.json", "picked.csv"})
  {
    const std::string fileName = densecorr::testing::outputPath(name);
    vtkNew<vtkDCLandmarkWriter> writer;
    writer->GlobalWarningDisplayOff();
    writer->SetInputData(0, sphere);
    writer->SetFileName(fileName.c_str());
    writer->Write();
    const bool csv = name == "picked.csv";
    if (csv)
    {
      // CSV has no closed paths: saying so beats dropping them.
      EXPECT_NE(std::string(writer->GetLastError()).find("a CSV file has no closed paths"),
        std::string::npos)
        << writer->GetLastError();
      vtkNew<vtkDCPickedLandmarks> noPath;
      noPath->SetInputData(sphere);
      noPath->Update();
      writer->SetInputConnection(0, noPath->GetOutputPort());
      writer->Write();
    }
    ASSERT_STREQ(writer->GetLastError(), "") << name;
    const auto read = densecorr::readMeshLandmarks(fileName);
    ASSERT_EQ(read.points.size(), 5u) << name;
    const auto ellipsoid = densecorr::testing::cgalMesh("sphere");
    for (const auto& point : read.points)
    {
      const int index = std::stoi(point.label.substr(1)) - 1;
      const int vertex = std::vector<int>{8, 11, 117, 0, 70}[index];
      EXPECT_EQ(point.position, ellipsoid.points.row(vertex).transpose()) << name << point.label;
    }
    ASSERT_EQ(read.closedCurves.size(), csv ? 0u : 1u) << name;
  }
}

TEST(vtkDCLandmarkWriter, WritesOpenPathsToAPairAndToMarkupsAsCurves)
{
  const std::vector<vtkIdType> ids = {8, 11, 117, 0, 70, 5};
  const auto sphere = picked("sphere", ids, "L1 L2 L3", {"L2 L4 L5", "L4 L6"});
  // A pair, the target drawing no path: it takes the source's.
  const std::string pairName = densecorr::testing::outputPath("slit.landmarks.json");
  vtkNew<vtkDCLandmarkWriter> writer;
  writer->SetInputData(0, sphere);
  writer->SetInputData(1, picked("ellipsoid", ids, nullptr));
  writer->SetFileName(pairName.c_str());
  ASSERT_EQ(writer->Write(), 1);
  ASSERT_STREQ(writer->GetLastError(), "");
  const auto file = densecorr::readLandmarks(pairName);
  EXPECT_EQ(file.openPaths, (std::vector<std::vector<int>>{{1, 3, 4}, {3, 5}}));
  EXPECT_EQ(file.closedPaths, (std::vector<std::vector<int>>{{0, 1, 2}}));
  // One mesh's, as 3D Slicer markups: each open path a "Curve".
  const std::string markupsName = densecorr::testing::outputPath("slit.mrk.json");
  vtkNew<vtkDCLandmarkWriter> single;
  single->SetInputData(0, sphere);
  single->SetFileName(markupsName.c_str());
  ASSERT_EQ(single->Write(), 1);
  ASSERT_STREQ(single->GetLastError(), "");
  EXPECT_NE(contents(markupsName).find("\"type\": \"Curve\""), std::string::npos);
  const auto read = densecorr::readMeshLandmarks(markupsName);
  ASSERT_EQ(read.openCurves.size(), 2u);
  std::vector<std::vector<std::string>> labels;
  for (const auto& curve : read.openCurves)
  {
    labels.emplace_back();
    for (const int point : curve.points)
    {
      labels.back().push_back(read.points[point].label);
    }
  }
  EXPECT_EQ(labels, (std::vector<std::vector<std::string>>{{"L2", "L4", "L5"}, {"L4", "L6"}}));
  const auto mesh = densecorr::testing::cgalMesh("sphere");
  for (const auto& point : read.points)
  {
    const int index = std::stoi(point.label.substr(1)) - 1;
    EXPECT_EQ(point.position, mesh.points.row(ids[index]).transpose()) << point.label;
  }
}
