// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCLandmarkReader.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/Landmarks.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <fstream>

namespace
{
namespace schema = densecorr::vtk::schema;

std::string landmarkName(vtkPolyData* landmarks, vtkIdType i)
{
  return vtkStringArray::SafeDownCast(
    landmarks->GetPointData()->GetAbstractArray(schema::LandmarkName))
    ->GetValue(i);
}
} // namespace

TEST(vtkDCLandmarkReader, PlacesEachSideOfADensecorrFileOnItsMesh)
{
  const std::string fileName =
    densecorr::testing::testingDataPath("sphere_ellipsoid.landmarks.json");
  const auto file = densecorr::readLandmarks(fileName);
  for (const auto& [side, meshName] : {std::pair{vtkDCLandmarkReader::SOURCE, "sphere"},
         std::pair{vtkDCLandmarkReader::TARGET, "ellipsoid"}})
  {
    const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath(meshName));
    vtkNew<vtkDCLandmarkReader> reader;
    reader->SetFileName(fileName.c_str());
    reader->SetSide(side);
    reader->SetInputData(mesh);
    reader->Update();
    ASSERT_STREQ(reader->GetLastError(), "");
    vtkPolyData* landmarks = reader->GetOutput();
    ASSERT_EQ(landmarks->GetNumberOfPoints(), static_cast<vtkIdType>(file.landmarks.size()));
    EXPECT_EQ(landmarks->GetNumberOfVerts(), landmarks->GetNumberOfPoints());
    for (std::size_t i = 0; i < file.landmarks.size(); ++i)
    {
      const auto& location =
        side == vtkDCLandmarkReader::SOURCE ? file.landmarks[i].source : file.landmarks[i].target;
      double at[3];
      landmarks->GetPoint(static_cast<vtkIdType>(i), at);
      double vertex[3];
      mesh->GetPoint(location.surface.vertex, vertex);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_EQ(at[k], vertex[k]) << file.landmarks[i].name;
      }
      EXPECT_EQ(landmarkName(landmarks, static_cast<vtkIdType>(i)), file.landmarks[i].name);
    }
    const auto read = schema::readLandmarkSet(landmarks, "read back");
    ASSERT_EQ(read.closedCurves.size(), 1u);
    EXPECT_EQ(read.closedCurves[0].points, file.closedPaths[0]);
  }
}

TEST(vtkDCLandmarkReader, NeedsTheMeshForVertexLocationsOnly)
{
  vtkNew<vtkDCLandmarkReader> reader;
  reader->GlobalWarningDisplayOff();
  reader->SetFileName(
    densecorr::testing::testingDataPath("sphere_ellipsoid.landmarks.json").c_str());
  reader->Update();
  const std::string message = reader->GetLastError();
  EXPECT_NE(message.find("landmark \"e0\""), std::string::npos) << message;
  EXPECT_NE(message.find("only be placed with the mesh"), std::string::npos) << message;

  const std::string csv = densecorr::testing::outputPath("picked.csv");
  std::ofstream(csv) << "name,x,y,z\ntip,1,2,3\nbase,-1,0.5,2\n";
  reader->SetFileName(csv.c_str());
  reader->Update();
  ASSERT_STREQ(reader->GetLastError(), "");
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), 2);
  double at[3];
  reader->GetOutput()->GetPoint(1, at);
  EXPECT_EQ(at[0], -1.0);
  EXPECT_EQ(at[1], 0.5);
  EXPECT_EQ(landmarkName(reader->GetOutput(), 0), "tip");
}

TEST(vtkDCLandmarkReader, SnapsPerMeshFilesOntoTheMesh)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  double vertex[3];
  mesh->GetPoint(70, vertex);
  const std::string csv = densecorr::testing::outputPath("above_the_sphere.csv");
  std::ofstream(csv) << "name,x,y,z\nnorth," << 1.01 * vertex[0] << "," << 1.01 * vertex[1] << ","
                     << 1.01 * vertex[2] << "\n";
  vtkNew<vtkDCLandmarkReader> reader;
  reader->SetFileName(csv.c_str());
  reader->SetInputData(mesh);
  reader->Update();
  ASSERT_STREQ(reader->GetLastError(), "");
  double at[3];
  reader->GetOutput()->GetPoint(0, at);
  const double radius =
    std::sqrt(vertex[0] * vertex[0] + vertex[1] * vertex[1] + vertex[2] * vertex[2]);
  for (int k = 0; k < 3; ++k)
  {
    // On the surface, not at the file's point 1% of the radius above it.
    EXPECT_NEAR(at[k], vertex[k], 2e-3 * radius);
  }
  EXPECT_TRUE(vtkDCLandmarkReader::CanReadFile("a.MRK.JSON"));
  EXPECT_TRUE(vtkDCLandmarkReader::CanReadFile("a.landmarks.json"));
  EXPECT_FALSE(vtkDCLandmarkReader::CanReadFile("a.off"));
}
