// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDCMeshReader and texture coordinates: an .obj with one vt per vertex
// gives point TCoords, one with a texture seam none and the reason, and
// .vtp and .vtk keep theirs through the triangulation.
#include "DenseCorrTestData.h"
#include "densecorr/OBJReader.h"
#include "vtkDCMeshReader.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <fstream>

namespace
{
// Two quads side by side, vt (x / 2, y) at each of the six vertices.
const char* const strip = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
                          "vt 0 0\nvt 0.5 0\nvt 1 0\nvt 0 1\nvt 0.5 1\nvt 1 1\n";

std::string written(const std::string& name, const std::string& text)
{
  const std::string file = densecorr::testing::outputPath(name);
  std::ofstream(file) << text;
  return file;
}

vtkSmartPointer<vtkPolyData> read(const std::string& file)
{
  vtkNew<vtkDCMeshReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetLastError(), "") << file;
  vtkSmartPointer<vtkPolyData> mesh = reader->GetOutput();
  return mesh;
}

vtkStringArray* problemOf(vtkPolyData* mesh)
{
  return vtkStringArray::SafeDownCast(
    mesh->GetFieldData()->GetAbstractArray(vtkDCMeshReader::GetTextureCoordinatesProblemName()));
}
} // namespace

TEST(vtkDCMeshReaderTextureCoordinates, AnOBJWithOneVtPerVertexHasPointTCoords)
{
  const auto mesh =
    read(written("uv_strip.obj", std::string(strip) + "f 1/1 2/2 5/5 4/4\nf 2/2 3/3 6/6 5/5\n"));
  ASSERT_EQ(mesh->GetNumberOfCells(), 4);
  vtkDataArray* tcoords = mesh->GetPointData()->GetTCoords();
  ASSERT_NE(tcoords, nullptr);
  EXPECT_STREQ(tcoords->GetName(), "TCoords");
  EXPECT_EQ(tcoords->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(tcoords->GetNumberOfComponents(), 2);
  ASSERT_EQ(tcoords->GetNumberOfTuples(), 6);
  for (vtkIdType i = 0; i < 6; ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    EXPECT_EQ(tcoords->GetComponent(i, 0), x[0] / 2) << i;
    EXPECT_EQ(tcoords->GetComponent(i, 1), x[1]) << i;
  }
  EXPECT_EQ(problemOf(mesh), nullptr);
}

TEST(vtkDCMeshReaderTextureCoordinates, AnOBJWithASeamHasNoneAndSaysWhichVertex)
{
  // The right quad's texture starts again at u = 0: vertices 1 and 4 (0-based)
  // have two vt each.
  const std::string file = written(
    "uv_seam.obj", std::string(strip) + "vt 0 0\nvt 0 1\nf 1/1 2/2 5/5 4/4\nf 2/7 3/3 6/6 5/8\n");
  const auto mesh = read(file);
  EXPECT_EQ(mesh->GetNumberOfCells(), 4);
  EXPECT_EQ(mesh->GetPointData()->GetTCoords(), nullptr);
  EXPECT_EQ(mesh->GetPointData()->GetNumberOfArrays(), 0);
  vtkStringArray* problem = problemOf(mesh);
  ASSERT_NE(problem, nullptr);
  ASSERT_EQ(problem->GetNumberOfValues(), 1);
  EXPECT_EQ(problem->GetValue(0),
    file +
      ":16: vertex 1 has two texture coordinates, vt 7 (0, 0) here and vt 2 (0.5, 0) on line 15: "
      "a texture seam, which texture coordinates held one per vertex cannot represent");
}

TEST(vtkDCMeshReaderTextureCoordinates, AnOBJWhoseFacesNameNoVtReadsAsBefore)
{
  const std::string file =
    written("uv_none.obj", std::string(strip) + "f 1 2 5 4\nf 2//1 3//1 6//1 5//1\n");
  const auto mesh = read(file);
  const auto before = densecorr::vtk::toPolyData(densecorr::readOBJ(file));
  EXPECT_EQ(mesh->GetPointData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(mesh->GetFieldData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(densecorr::vtk::toTriangleMesh(mesh, file).triangles,
    densecorr::vtk::toTriangleMesh(before, file).triangles);
}

TEST(vtkDCMeshReaderTextureCoordinates, VTPAndLegacyVTKKeepTheirTCoordsThroughTheTriangulation)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> uv;
  uv->SetName("UV");
  uv->SetNumberOfComponents(2);
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(i % 3, i / 3, 0);
    uv->InsertNextTuple2(0.5 * (i % 3), i / 3);
  }
  vtkNew<vtkCellArray> quads;
  const vtkIdType left[4] = {0, 1, 4, 3}, right[4] = {1, 2, 5, 4};
  quads->InsertNextCell(4, left);
  quads->InsertNextCell(4, right);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->SetTCoords(uv);
  const std::string vtp = densecorr::testing::outputPath("uv_strip.vtp");
  densecorr::vtk::writePolyData(mesh, vtp);
  // The same in a legacy file, as vtkPolyDataWriter writes one.
  const std::string vtk = written("uv_strip.vtk",
    "# vtk DataFile Version 5.1\nuv strip\nASCII\nDATASET POLYDATA\nPOINTS 6 float\n"
    "0 0 0 1 0 0 2 0 0 0 1 0 1 1 0 2 1 0\nPOLYGONS 3 8\nOFFSETS vtktypeint64\n0 4 8\n"
    "CONNECTIVITY vtktypeint64\n0 1 4 3 1 2 5 4\nPOINT_DATA 6\nTEXTURE_COORDINATES UV 2 float\n"
    "0 0 0.5 0 1 0 0 1 0.5 1 1 1\n");
  for (const std::string& file : {vtp, vtk})
  {
    const auto read = densecorr::vtk::readMesh(file);
    EXPECT_EQ(read->GetNumberOfCells(), 4) << file;
    vtkDataArray* tcoords = read->GetPointData()->GetTCoords();
    ASSERT_NE(tcoords, nullptr) << file;
    EXPECT_STREQ(tcoords->GetName(), "UV") << file;
    for (vtkIdType i = 0; i < 6; ++i)
    {
      EXPECT_EQ(tcoords->GetComponent(i, 0), uv->GetComponent(i, 0)) << file << " " << i;
      EXPECT_EQ(tcoords->GetComponent(i, 1), uv->GetComponent(i, 1)) << file << " " << i;
    }
  }
}
