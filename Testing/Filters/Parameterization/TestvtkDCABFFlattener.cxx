// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <sstream>

TEST(vtkDCABFFlattener, FlattensEachPartOfTheCutSphereWithoutFlips)
{
  auto sphere = densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere"));
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(sphere);
  cutter->SetLandmarkFileName(densecorr::testing::testingDataPath("sphere.landmarks.json").c_str());
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputConnection(cutter->GetOutputPort(0));
  flattener->Update();
  ASSERT_STREQ(flattener->GetLastError(), "");
  vtkPolyData* cut = cutter->GetOutput(0);
  vtkPolyData* flat = flattener->GetOutput();
  ASSERT_EQ(flat->GetNumberOfPoints(), cut->GetNumberOfPoints());
  ASSERT_EQ(flat->GetNumberOfCells(), cut->GetNumberOfCells());
  vtkDataArray* position = flat->GetPointData()->GetArray("Position3D");
  ASSERT_NE(position, nullptr);
  for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i)
  {
    double x[3];
    cut->GetPoint(i, x);
    ASSERT_EQ(position->GetComponent(i, 0), x[0]);
    ASSERT_EQ(flat->GetPoint(i)[2], 0.0);
  }
  // Arrays of the cut travel on.
  EXPECT_NE(flat->GetCellData()->GetArray("PartId"), nullptr);
  EXPECT_NE(flat->GetPointData()->GetArray("OriginalPointId"), nullptr);
  vtkFieldData* field = flat->GetFieldData();
  auto* method = vtkStringArray::SafeDownCast(field->GetAbstractArray("PartMethod"));
  ASSERT_EQ(method->GetNumberOfValues(), 2);
  for (vtkIdType p = 0; p < 2; ++p)
  {
    EXPECT_EQ(method->GetValue(p), "ABF++");
    EXPECT_EQ(field->GetArray("PartFlipped")->GetComponent(p, 0), 0);
    // A hemisphere cannot be flattened isometrically, but ABF++ keeps it mild.
    const double l2 = field->GetArray("PartStretchL2")->GetComponent(p, 0);
    EXPECT_GT(l2, 1.0);
    EXPECT_LT(l2, 1.3);
  }
  EXPECT_EQ(flat->GetCellData()->GetArray("Flipped")->GetRange()[1], 0.0);
  std::ostringstream print;
  flattener->Print(print);
  EXPECT_NE(print.str().find("MaximumIterations: 20"), std::string::npos);
}

TEST(vtkDCABFFlattener, CylinderPatchWithoutPartIdFlattensIsometrically)
{
  // A grid rolled onto a quarter cylinder is developable: stretch 1.
  auto mesh = densecorr::testing::grid(20, 10, 0.05);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const double angle = mesh.points(v, 0);
    mesh.points.row(v) << std::sin(angle), mesh.points(v, 1), 1.0 - std::cos(angle);
  }
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputData(densecorr::vtk::toPolyData(mesh));
  flattener->Update();
  ASSERT_STREQ(flattener->GetLastError(), "");
  vtkFieldData* field = flattener->GetOutput()->GetFieldData();
  EXPECT_NEAR(field->GetArray("PartStretchL2")->GetComponent(0, 0), 1.0, 1e-6);
  EXPECT_NEAR(field->GetArray("PartStretchLinf")->GetComponent(0, 0), 1.0, 1e-6);
}

TEST(vtkDCABFFlattener, PartThatIsNotADiskFailsNamingThePart)
{
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere")));
  flattener->GlobalWarningDisplayOff();
  flattener->Update();
  flattener->GlobalWarningDisplayOn();
  EXPECT_NE(std::string(flattener->GetLastError()).find("part 0"), std::string::npos)
    << flattener->GetLastError();
}
