// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCLandmarkReader.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/Landmarks.h"

#include <vtkFieldData.h>
#include <vtkIntArray.h>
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

TEST(vtkDCLandmarkReader, GivesOpenPathsAsTheOpenPathsArrays)
{
  // A densecorr file and a 3D Slicer file with the same slit, read alike.
  const std::string json = densecorr::testing::outputPath("slit.landmarks.json");
  std::ofstream(json) << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [
    {"name": "a", "source": {"point": [1, 0, 0]}, "target": {"point": [0, 0, 0]}},
    {"name": "b", "source": {"point": [0, 1, 0]}, "target": {"point": [0, 0, 0]}},
    {"name": "c", "source": {"point": [0, 0, 1]}, "target": {"point": [0, 0, 0]}},
    {"name": "tip", "source": {"point": [0.5, 0.5, 0.5]}, "target": {"point": [0, 0, 0]}}],
    "closed_paths": [["a", "b", "c"]], "open_paths": [["b", "tip"]]})";
  const std::string markups = densecorr::testing::outputPath("slit.mrk.json");
  std::ofstream(markups) << R"({"markups": [
    {"type": "ClosedCurve", "name": "rim", "controlPoints": [
      {"label": "a", "position": [1, 0, 0]}, {"label": "b", "position": [0, 1, 0]},
      {"label": "c", "position": [0, 0, 1]}]},
    {"type": "Curve", "name": "slit", "controlPoints": [
      {"label": "b", "position": [0, 1.1, 0]}, {"label": "tip", "position": [0.5, 0.5, 0.5]}]}]})";
  for (const std::string& fileName : {json, markups})
  {
    vtkNew<vtkDCLandmarkReader> reader;
    reader->SetFileName(fileName.c_str());
    reader->Update();
    ASSERT_STREQ(reader->GetLastError(), "") << fileName;
    vtkFieldData* field = reader->GetOutput()->GetFieldData();
    vtkDataArray* values = field->GetArray(schema::OpenPaths);
    vtkDataArray* offsets = field->GetArray(schema::OpenPathsOffsets);
    ASSERT_NE(values, nullptr) << fileName;
    ASSERT_NE(offsets, nullptr) << fileName;
    ASSERT_EQ(values->GetNumberOfTuples(), 2) << fileName;
    EXPECT_EQ(landmarkName(reader->GetOutput(), static_cast<vtkIdType>(values->GetTuple1(0))), "b");
    EXPECT_EQ(
      landmarkName(reader->GetOutput(), static_cast<vtkIdType>(values->GetTuple1(1))), "tip");
    ASSERT_EQ(offsets->GetNumberOfTuples(), 2) << fileName;
    EXPECT_EQ(offsets->GetTuple1(1), 2.0);
    const auto read = schema::readLandmarkSet(reader->GetOutput(), "read back");
    ASSERT_EQ(read.openCurves.size(), 1u);
    EXPECT_EQ(read.points[read.openCurves[0].points[0]].position, Eigen::Vector3d(0, 1, 0));
    EXPECT_EQ(read.points[read.openCurves[0].points[1]].position, Eigen::Vector3d(0.5, 0.5, 0.5));
  }
}

TEST(vtkDCLandmarkReader, OpenPathsAsDataAreCheckedAsInAFile)
{
  vtkNew<vtkDCLandmarkReader> reader;
  const std::string json = densecorr::testing::outputPath("slit2.landmarks.json");
  std::ofstream(json) << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [
    {"name": "a", "source": {"point": [1, 0, 0]}, "target": {"point": [0, 0, 0]}},
    {"name": "b", "source": {"point": [0, 1, 0]}, "target": {"point": [0, 0, 0]}},
    {"name": "c", "source": {"point": [0, 0, 1]}, "target": {"point": [0, 0, 0]}},
    {"name": "tip", "source": {"point": [0.5, 0.5, 0.5]}, "target": {"point": [0, 0, 0]}}],
    "closed_paths": [["a", "b", "c"]], "open_paths": [["b", "tip"]]})";
  reader->SetFileName(json.c_str());
  reader->Update();
  ASSERT_STREQ(reader->GetLastError(), "");
  vtkNew<vtkPolyData> data;
  data->DeepCopy(reader->GetOutput());
  const auto errorOf = [&]()
  {
    try
    {
      schema::readLandmarkSet(data, "the landmarks");
    }
    catch (const densecorr::Error& error)
    {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  // The tip onto the closed path: the rules of open paths.
  auto* values = vtkIntArray::SafeDownCast(data->GetFieldData()->GetArray(schema::OpenPaths));
  ASSERT_NE(values, nullptr);
  values->SetValue(1, 2);
  EXPECT_EQ(errorOf(),
    "the landmarks: open path 0: entry 1, \"c\", is on closed path 0: only an open path's first "
    "landmark may be on another path (open paths form trees hanging off the closed paths)");
  values->SetValue(1, 4);
  EXPECT_NE(
    errorOf().find("'OpenPaths' has the value 4 at index 1, outside 0 to 3"), std::string::npos)
    << errorOf();
  data->GetFieldData()->RemoveArray(schema::OpenPathsOffsets);
  EXPECT_EQ(errorOf(),
    "the landmarks: the field arrays 'OpenPaths' and 'OpenPathsOffsets' come together (the "
    "paths' point indices, and where each path starts)");
  // Data from before open paths, with neither array, has none.
  data->GetFieldData()->RemoveArray(schema::OpenPaths);
  EXPECT_TRUE(schema::readLandmarkSet(data, "the landmarks").openCurves.empty());
}
