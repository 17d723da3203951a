// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCLandmarkReader.h"
#include "vtkDCMeshReader.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
vtkSmartPointer<vtkPolyData> sphere()
{
  return densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
}
} // namespace

TEST(vtkDCPathCutter, SegmentsTheSphereWithAllArrays)
{
  auto mesh = sphere();
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(mesh);
  cutter->SetLandmarkFileName(densecorr::testing::testingDataPath("sphere.landmarks.json").c_str());
  cutter->Update();
  ASSERT_STREQ(cutter->GetLastError(), "");
  vtkPolyData* out = cutter->GetOutput(0);
  for (const char* name :
    {"OriginalPointId", "InputCellId", "InputBarycentric", "UncutPointId", "LandmarkId"})
  {
    ASSERT_NE(out->GetPointData()->GetArray(name), nullptr) << name;
  }
  ASSERT_NE(out->GetCellData()->GetArray("PartId"), nullptr);
  // Point i of the input is point i of the output.
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    mesh->GetPoint(i, a);
    out->GetPoint(i, b);
    ASSERT_EQ(a[0], b[0]);
    ASSERT_EQ(out->GetPointData()->GetArray("OriginalPointId")->GetComponent(i, 0), i);
  }
  const auto sets =
    densecorr::partLandmarkSets(densecorr::vtk::schema::readSegmentedMesh(out, "sphere", false));
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(
    densecorr::vtk::schema::readSegmentedMesh(out, "sphere", false).landmarkNames.size(), 7u);
  EXPECT_EQ(cutter->GetPaths()->GetNumberOfCells(), 5);

  // What is written is what is read back (binary inline .vtp).
  const std::string file = densecorr::testing::outputPath("sphere_cut.vtp");
  densecorr::vtk::writePolyData(out, file);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), out->GetNumberOfCells());
  EXPECT_EQ(densecorr::partLandmarkSets(
              densecorr::vtk::schema::readSegmentedMesh(reader->GetOutput(), "read back", false)),
    sets);

  std::ostringstream print;
  cutter->Print(print);
  EXPECT_NE(print.str().find("LandmarkFileName: "), std::string::npos);
  EXPECT_NE(print.str().find("GeodesicMethod: smooth"), std::string::npos);
}

TEST(vtkDCPathCutter, CutsAsTheFileDoesWithLandmarksOnItsInput)
{
  const std::string fileName = densecorr::testing::testingDataPath("sphere.landmarks.json");
  auto mesh = sphere();
  vtkNew<vtkDCPathCutter> fromFile;
  fromFile->SetInputData(mesh);
  fromFile->SetLandmarkFileName(fileName.c_str());
  fromFile->Update();
  vtkNew<vtkDCLandmarkReader> reader;
  reader->SetFileName(fileName.c_str());
  reader->SetInputData(mesh);
  vtkNew<vtkDCPathCutter> fromData;
  fromData->SetInputData(mesh);
  fromData->SetLandmarksConnection(reader->GetOutputPort());
  // The data wins over a file that is set too (and does not exist).
  fromData->SetLandmarkFileName("/nonexistent.landmarks.json");
  fromData->Update();
  ASSERT_STREQ(fromData->GetLastError(), "");
  vtkPolyData* a = fromFile->GetOutput(0);
  vtkPolyData* b = fromData->GetOutput(0);
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  double largest = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    largest =
      std::max({largest, std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
  }
  EXPECT_LT(largest, 1e-12);
  EXPECT_EQ(fromData->GetPaths()->GetNumberOfCells(), fromFile->GetPaths()->GetNumberOfCells());
}

TEST(vtkDCPathCutter, BadLandmarkFileFailsTheUpdateWithItsName)
{
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(sphere());
  cutter->SetLandmarkFileName("/nonexistent/pair.landmarks.json");
  cutter->GlobalWarningDisplayOff();
  cutter->Update();
  EXPECT_NE(
    std::string(cutter->GetLastError()).find("/nonexistent/pair.landmarks.json"), std::string::npos)
    << cutter->GetLastError();
  EXPECT_EQ(cutter->GetOutput(0)->GetNumberOfCells(), 0);
  cutter->GlobalWarningDisplayOn();
}

TEST(vtkDCPathCutter, RoutesTouchingGeodesicsApartAndWarns)
{
  // The loop through the bull's hooves: two geodesics at a hoof run up the
  // same side of its leg; the filter routes one round the other and warns.
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("bull")));
  cutter->SetLandmarkFileName(
    densecorr::testing::testingDataPath("cow_bull_hooves.landmarks.json").c_str());
  cutter->SetSideToTarget();
  int warnings = 0;
  vtkNew<vtkCallbackCommand> countWarnings;
  countWarnings->SetClientData(&warnings);
  countWarnings->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  cutter->AddObserver(vtkCommand::WarningEvent, countWarnings);
  cutter->Update();
  ASSERT_STREQ(cutter->GetLastError(), "");
  EXPECT_GE(warnings, 1);
  EXPECT_EQ(densecorr::partLandmarkSets(
              densecorr::vtk::schema::readSegmentedMesh(cutter->GetOutput(0), "bull", false))
              .size(),
    2u);
  EXPECT_EQ(cutter->GetPaths()->GetNumberOfCells(), 4);
}
