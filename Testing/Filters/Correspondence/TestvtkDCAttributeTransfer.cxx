// SPDX-License-Identifier: GPL-3.0-or-later
// vtkDCAttributeTransfer's texture coordinates (TransferTextureCoordinates):
// carried alone or with named arrays, blended whatever their type, the
// output's active TCoords, and a clear error where the mesh has none.
#include "DenseCorrTestData.h"
#include "vtkDCAttributeTransfer.h"
#include "vtkDCMeshReader.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

namespace
{
/// The bull, and a map of its own points onto random places of its own
/// triangles (every 50th point without an image): the answers are known.
struct Fixture
{
  densecorr::TriangleMesh mesh = densecorr::testing::cgalMesh("bull");
  densecorr::MeshMap map;
  vtkSmartPointer<vtkPolyData> mapping;

  Fixture()
  {
    std::mt19937 random(15);
    std::uniform_int_distribution<int> triangle(0, mesh.triangleCount() - 1);
    std::uniform_real_distribution<double> weight(0.0, 1.0);
    const int n = mesh.vertexCount();
    map.triangle.resize(n);
    map.barycentric.resize(n, 3);
    map.point.resize(n, 3);
    for (int v = 0; v < n; ++v)
    {
      map.triangle[v] = v % 50 == 7 ? -1 : triangle(random);
      Eigen::RowVector3d w(weight(random), weight(random), weight(random));
      map.barycentric.row(v) = w / w.sum();
      map.point.row(v).setZero();
      for (int k = 0; k < 3 && map.triangle[v] >= 0; ++k)
      {
        map.point.row(v) +=
          map.barycentric(v, k) * mesh.points.row(mesh.triangles(map.triangle[v], k));
      }
    }
    mapping = densecorr::vtk::schema::mappingPolyData(mesh, map, "Source");
  }

  /// The bull with texture coordinates `tcoords` (u, v from x and y, whole
  /// numbers from -50 to 50: a pixel's place, about 2 apart along an edge), an
  /// integer label and a cell array.
  vtkSmartPointer<vtkPolyData> textured(vtkDataArray* tcoords) const
  {
    auto textured = densecorr::vtk::toPolyData(mesh);
    tcoords->SetNumberOfComponents(2);
    tcoords->SetNumberOfTuples(mesh.vertexCount());
    vtkNew<vtkIntArray> label;
    label->SetName("Label");
    label->SetNumberOfTuples(mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      tcoords->SetComponent(v, 0, std::round(100 * mesh.points(v, 0)));
      tcoords->SetComponent(v, 1, std::round(100 * mesh.points(v, 1)));
      label->SetValue(v, v % 3);
    }
    textured->GetPointData()->SetTCoords(tcoords);
    textured->GetPointData()->AddArray(label);
    vtkNew<vtkDoubleArray> area;
    area->SetName("Area");
    area->SetNumberOfTuples(mesh.triangleCount());
    area->Fill(1.0);
    textured->GetCellData()->AddArray(area);
    return textured;
  }

  /// The blend of `tcoords` at point v's image, as FORMATS.md says.
  Eigen::RowVector2d expected(vtkDataArray* tcoords, int v) const
  {
    Eigen::RowVector2d uv = Eigen::RowVector2d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      const int corner = mesh.triangles(map.triangle[v], k);
      uv += map.barycentric(v, k) *
        Eigen::RowVector2d(tcoords->GetComponent(corner, 0), tcoords->GetComponent(corner, 1));
    }
    return uv;
  }
};

vtkPolyData* carry(vtkDCAttributeTransfer* transfer, vtkPolyData* mesh, vtkPolyData* mapping)
{
  transfer->SetMeshData(mesh);
  transfer->SetMapData(mapping);
  transfer->Update();
  return transfer->GetOutput();
}
} // namespace

TEST(vtkDCAttributeTransfer, TextureCoordinatesAloneAreBlendedIntoTheOutputsTCoords)
{
  const Fixture fixture;
  vtkNew<vtkFloatArray> uv;
  uv->SetName("UV");
  const auto mesh = fixture.textured(uv);
  vtkNew<vtkDCAttributeTransfer> transfer;
  EXPECT_FALSE(transfer->GetTransferTextureCoordinates());
  transfer->TransferTextureCoordinatesOn();
  vtkPolyData* output = carry(transfer, mesh, fixture.mapping);
  ASSERT_STREQ(transfer->GetLastError(), "");
  vtkDataArray* carried = output->GetPointData()->GetTCoords();
  ASSERT_NE(carried, nullptr);
  EXPECT_STREQ(carried->GetName(), "UV");
  EXPECT_EQ(carried->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(carried->GetNumberOfComponents(), 2);
  // Only the texture coordinates: no label, no cell array.
  EXPECT_EQ(output->GetPointData()->GetArray("Label"), nullptr);
  EXPECT_EQ(output->GetCellData()->GetArray("Area"), nullptr);
  double worst = 0.0;
  for (int v = 0; v < fixture.mesh.vertexCount(); ++v)
  {
    if (fixture.map.triangle[v] < 0)
    {
      EXPECT_TRUE(std::isnan(carried->GetComponent(v, 0))) << v;
      continue;
    }
    const Eigen::RowVector2d got(carried->GetComponent(v, 0), carried->GetComponent(v, 1));
    worst = std::max(worst, (got - fixture.expected(uv, v)).cwiseAbs().maxCoeff());
  }
  // Float storage: round-off of values up to 50 in magnitude (ulp 4e-6).
  EXPECT_LT(worst, 1e-4);
}

TEST(vtkDCAttributeTransfer, IntegerTextureCoordinatesAreBlendedNotLabels)
{
  const Fixture fixture;
  vtkNew<vtkIntArray> uv;
  uv->SetName("PixelUV");
  const auto mesh = fixture.textured(uv);
  vtkNew<vtkDCAttributeTransfer> transfer;
  transfer->AddArrayName("Label");
  transfer->SetTransferTextureCoordinates(true);
  vtkPolyData* output = carry(transfer, mesh, fixture.mapping);
  ASSERT_STREQ(transfer->GetLastError(), "");
  vtkDataArray* carried = output->GetPointData()->GetTCoords();
  ASSERT_NE(carried, nullptr);
  EXPECT_STREQ(carried->GetName(), "PixelUV");
  EXPECT_EQ(carried->GetDataType(), VTK_DOUBLE);
  // The named label comes too, by the nearest corner; the cell array, not named, does not.
  vtkDataArray* label = output->GetPointData()->GetArray("Label");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->GetDataType(), VTK_INT);
  EXPECT_EQ(output->GetCellData()->GetArray("Area"), nullptr);
  int differing = 0, blended = 0;
  for (int v = 0; v < fixture.mesh.vertexCount(); ++v)
  {
    if (fixture.map.triangle[v] < 0)
    {
      EXPECT_TRUE(std::isnan(carried->GetComponent(v, 0))) << v;
      EXPECT_EQ(label->GetComponent(v, 0), -1.0) << v;
      continue;
    }
    const Eigen::RowVector2d got(carried->GetComponent(v, 0), carried->GetComponent(v, 1));
    EXPECT_LT((got - fixture.expected(uv, v)).cwiseAbs().maxCoeff(), 1e-12) << v;
    const auto corners = fixture.mesh.triangles.row(fixture.map.triangle[v]);
    const double u0 = uv->GetComponent(corners(0), 0);
    if (u0 != uv->GetComponent(corners(1), 0) || u0 != uv->GetComponent(corners(2), 0))
    {
      ++differing;
      blended += got(0) != std::round(got(0));
    }
  }
  // Random weights between corners of different values: a value between
  // them, no corner's (a label would be one).
  EXPECT_GT(differing, fixture.mesh.vertexCount() / 4);
  EXPECT_GT(blended, 0.99 * differing);
}

TEST(vtkDCAttributeTransfer, UnnamedTextureCoordinatesAreStillTheOutputsTCoords)
{
  const Fixture fixture;
  vtkNew<vtkDoubleArray> uv;
  const auto mesh = fixture.textured(uv);
  vtkNew<vtkDCAttributeTransfer> transfer;
  transfer->TransferTextureCoordinatesOn();
  vtkPolyData* output = carry(transfer, mesh, fixture.mapping);
  ASSERT_STREQ(transfer->GetLastError(), "");
  ASSERT_NE(output->GetPointData()->GetTCoords(), nullptr);
  const int v = fixture.map.triangle[0] >= 0 ? 0 : 1;
  EXPECT_NEAR(
    output->GetPointData()->GetTCoords()->GetComponent(v, 1), fixture.expected(uv, v)(1), 1e-12);
}

TEST(vtkDCAttributeTransfer, AMeshWithoutTextureCoordinatesIsAnErrorSayingWhy)
{
  const Fixture fixture;
  auto bare = densecorr::vtk::toPolyData(fixture.mesh);
  vtkNew<vtkDCAttributeTransfer> transfer;
  transfer->GlobalWarningDisplayOff();
  transfer->TransferTextureCoordinatesOn();
  carry(transfer, bare, fixture.mapping);
  EXPECT_STREQ(transfer->GetLastError(),
    "vtkDCAttributeTransfer: the mesh (input 0) has no texture coordinates (point TCoords) to "
    "carry");
  // The reader's reason, where it gave one (an .obj with a texture seam).
  vtkNew<vtkStringArray> why;
  why->SetName(vtkDCMeshReader::GetTextureCoordinatesProblemName());
  why->InsertNextValue("seam.obj:9: vertex 3 has two texture coordinates");
  bare->GetFieldData()->AddArray(why);
  bare->Modified();
  carry(transfer, bare, fixture.mapping);
  EXPECT_STREQ(transfer->GetLastError(),
    "vtkDCAttributeTransfer: the mesh (input 0) has no texture coordinates (point TCoords) to "
    "carry: seam.obj:9: vertex 3 has two texture coordinates");
  // Off, the same mesh carries nothing and is no error.
  transfer->TransferTextureCoordinatesOff();
  carry(transfer, bare, fixture.mapping);
  EXPECT_STREQ(transfer->GetLastError(), "");
  transfer->GlobalWarningDisplayOn();
}

TEST(vtkDCAttributeTransfer, OffEveryArrayIsCarriedAndPrintSelfSaysWhich)
{
  const Fixture fixture;
  vtkNew<vtkDoubleArray> uv;
  uv->SetName("UV");
  const auto mesh = fixture.textured(uv);
  vtkNew<vtkDCAttributeTransfer> transfer;
  vtkPolyData* output = carry(transfer, mesh, fixture.mapping);
  ASSERT_STREQ(transfer->GetLastError(), "");
  EXPECT_NE(output->GetPointData()->GetArray("Label"), nullptr);
  EXPECT_NE(output->GetCellData()->GetArray("Area"), nullptr);
  ASSERT_NE(output->GetPointData()->GetTCoords(), nullptr);
  EXPECT_STREQ(output->GetPointData()->GetTCoords()->GetName(), "UV");
  std::ostringstream off;
  transfer->Print(off);
  EXPECT_NE(off.str().find("ArrayNames: (all)\n"), std::string::npos) << off.str();
  EXPECT_NE(off.str().find("TransferTextureCoordinates: off\n"), std::string::npos);
  transfer->TransferTextureCoordinatesOn();
  std::ostringstream on;
  transfer->Print(on);
  EXPECT_NE(on.str().find("ArrayNames: (none)\n"), std::string::npos) << on.str();
  EXPECT_NE(on.str().find("TransferTextureCoordinates: on\n"), std::string::npos);
}
