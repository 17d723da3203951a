// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "vtkDCMeshReader.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <fstream>

TEST(vtkDCMeshReader, ReadsEveryFormatWithTheSameTriangles)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("bull"));
  ASSERT_EQ(mesh->GetNumberOfCells(), 12396);
  const auto reference = densecorr::vtk::toTriangleMesh(mesh, "bull");
  const std::string vtp = densecorr::testing::outputPath("bull.vtp");
  densecorr::vtk::writePolyData(mesh, vtp);
  vtkNew<vtkPLYWriter> ply;
  ply->SetInputData(mesh);
  ply->SetFileName(densecorr::testing::outputPath("bull.ply").c_str());
  ply->Write();
  for (const std::string name : {"bull.vtp", "bull.ply"})
  {
    const auto read = densecorr::vtk::toTriangleMesh(
      densecorr::vtk::readMesh(densecorr::testing::outputPath(name)), name);
    EXPECT_EQ(read.triangles, reference.triangles) << name;
    EXPECT_LT((read.points - reference.points).cwiseAbs().maxCoeff(), 1e-6) << name;
  }
}

TEST(vtkDCMeshReader, ExplainsAppendedModeAndUnknownFormats)
{
  const auto mesh = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  const std::string appended = densecorr::testing::outputPath("sphere_appended.vtp");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(appended.c_str());
  writer->SetDataModeToAppended();
  writer->Write();
  vtkNew<vtkDCMeshReader> reader;
  reader->GlobalWarningDisplayOff();
  reader->SetFileName(appended.c_str());
  reader->Update();
  const std::string message = reader->GetLastError();
  if (!message.empty())
  {
    // Debian 12's expat rejects appended XML: the message must say what to do.
    EXPECT_NE(message.find("binary"), std::string::npos) << message;
  }
  reader->SetFileName(densecorr::testing::outputPath("mesh.xyz").c_str());
  std::ofstream(densecorr::testing::outputPath("mesh.xyz")) << "1 2 3\n";
  reader->Update();
  EXPECT_NE(
    std::string(reader->GetLastError()).find("unknown mesh format '.xyz'"), std::string::npos);
  reader->GlobalWarningDisplayOn();
}

TEST(vtkDCMeshReader, RejectsNonManifoldMeshesNamingTheFile)
{
  const std::string file = densecorr::testing::outputPath("fin.off");
  std::ofstream(file)
    << "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  vtkNew<vtkDCMeshReader> reader;
  reader->GlobalWarningDisplayOff();
  reader->SetFileName(file.c_str());
  reader->Update();
  const std::string message = reader->GetLastError();
  EXPECT_NE(message.find("fin.off"), std::string::npos) << message;
  EXPECT_NE(message.find("non-manifold"), std::string::npos) << message;
  reader->SetValidate(false);
  reader->Update();
  EXPECT_STREQ(reader->GetLastError(), "");
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 3);
  reader->GlobalWarningDisplayOn();
}

TEST(vtkDCMeshReader, FansPolygonsInOrder)
{
  vtkNew<vtkPolyData> quad;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 5; ++i)
  {
    points->InsertNextPoint(std::cos(i * 1.2566), std::sin(i * 1.2566), 0.0);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType pentagon[5] = {0, 1, 2, 3, 4};
  polys->InsertNextCell(5, pentagon);
  quad->SetPoints(points);
  quad->SetPolys(polys);
  const auto triangles =
    densecorr::vtk::toTriangleMesh(densecorr::vtk::triangulateInOrder(quad), "pentagon");
  ASSERT_EQ(triangles.triangleCount(), 3);
  EXPECT_EQ(triangles.triangles.row(1), Eigen::RowVector3i(0, 2, 3));
}
