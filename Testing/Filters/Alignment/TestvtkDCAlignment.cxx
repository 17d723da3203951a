// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 3 and 4 on CGAL's sphere and ellipsoid (the sphere scaled by 0.4,
// 0.6, 1: a non-isometric pair), and the sphere mapped to itself.
#include "DenseCorrTestData.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <sstream>

namespace
{
/// Cuts and flattens one side of a pair.
vtkSmartPointer<vtkPolyData> flattened(
  const std::string& mesh, const std::string& landmarks, int side)
{
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(densecorr::vtk::readMesh(mesh));
  cutter->SetLandmarkFileName(landmarks.c_str());
  cutter->SetSide(side);
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputConnection(cutter->GetOutputPort(0));
  flattener->Update();
  EXPECT_STREQ(flattener->GetLastError(), "");
  return flattener->GetOutput();
}

double fieldValue(vtkPolyData* mesh, const char* name, vtkIdType part)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetComponent(part, 0) : -1.0;
}

struct Pair
{
  vtkSmartPointer<vtkPolyData> source, target;
};

Pair sphereAndEllipsoid()
{
  // The same landmarks on both: the ellipsoid is the sphere's affine image.
  const std::string landmarks =
    densecorr::testing::testingDataPath("sphere_ellipsoid.landmarks.json");
  return {flattened(densecorr::testing::cgalMeshPath("sphere"), landmarks, vtkDCPathCutter::SOURCE),
    flattened(densecorr::testing::cgalMeshPath("ellipsoid"), landmarks, vtkDCPathCutter::TARGET)};
}
} // namespace

TEST(vtkDCBoundaryTransfer, SphereAndEllipsoidBoundariesAlignWithoutFolds)
{
  const Pair pair = sphereAndEllipsoid();
  vtkNew<vtkDCBoundaryTransfer> transfer;
  transfer->SetSourceData(pair.source);
  transfer->SetTargetData(pair.target);
  transfer->Update();
  ASSERT_STREQ(transfer->GetLastError(), "");
  vtkPolyData* source = transfer->GetSourceOutput();
  vtkPolyData* target = transfer->GetTargetOutput();
  for (vtkIdType p = 0; p < 2; ++p)
  {
    const auto q = static_cast<vtkIdType>(fieldValue(source, "PartPartner", p));
    // Exactly one side of each pair gave the boundary: the lower-stretch one.
    const double sourceGave = fieldValue(source, "PartGaveBoundary", p);
    const double targetGave = fieldValue(target, "PartGaveBoundary", q);
    EXPECT_EQ(sourceGave + targetGave, 1.0);
    const double sourceL2 = fieldValue(pair.source, "PartStretchL2", p);
    const double targetL2 = fieldValue(pair.target, "PartStretchL2", q);
    EXPECT_EQ(sourceGave == 1.0, sourceL2 <= targetL2);
    EXPECT_EQ(fieldValue(source, "PartTransferFlipped", p), 0.0);
    EXPECT_EQ(fieldValue(target, "PartTransferFlipped", q), 0.0);
  }
  // The reference side did not move; the points stayed in order.
  ASSERT_EQ(source->GetNumberOfPoints(), pair.source->GetNumberOfPoints());
  ASSERT_EQ(target->GetNumberOfPoints(), pair.target->GetNumberOfPoints());
  std::ostringstream print;
  transfer->Print(print);
  EXPECT_NE(print.str().find("Reference: lower distortion"), std::string::npos);
}

TEST(vtkDCCageDeformer, SphereAndEllipsoidInteriorLandmarksMeetWithoutFolds)
{
  const Pair pair = sphereAndEllipsoid();
  vtkNew<vtkDCBoundaryTransfer> transfer;
  transfer->SetSourceData(pair.source);
  transfer->SetTargetData(pair.target);
  vtkNew<vtkDCCageDeformer> cage;
  cage->SetSourceConnection(transfer->GetOutputPort(0));
  cage->SetTargetConnection(transfer->GetOutputPort(1));
  cage->Update();
  ASSERT_STREQ(cage->GetLastError(), "");
  vtkPolyData* source = cage->GetSourceOutput();
  const double size = source->GetLength();
  for (vtkIdType p = 0; p < 2; ++p)
  {
    // Each half holds one interior landmark: a pole.
    EXPECT_EQ(fieldValue(source, "PartInteriorLandmarks", p), 1.0);
    EXPECT_LT(fieldValue(source, "PartLandmarkResidualAfter", p), 1e-9 * size);
    EXPECT_EQ(fieldValue(source, "PartCageFlipped", p), 0.0);
    EXPECT_EQ(fieldValue(source, "PartCageConverged", p), 1.0);
  }
}

TEST(vtkDCCageDeformer, PartsWithoutInteriorLandmarksPassThrough)
{
  // The sphere's landmarks: north and south are interior; without them the
  // parts would not pair. Map the sphere to itself: nothing moves.
  const std::string landmarks = densecorr::testing::testingDataPath("sphere.landmarks.json");
  const auto sphere =
    flattened(densecorr::testing::cgalMeshPath("sphere"), landmarks, vtkDCPathCutter::SOURCE);
  vtkNew<vtkDCBoundaryTransfer> transfer;
  transfer->SetSourceData(sphere);
  transfer->SetTargetData(sphere);
  vtkNew<vtkDCCageDeformer> cage;
  cage->SetSourceConnection(transfer->GetOutputPort(0));
  cage->SetTargetConnection(transfer->GetOutputPort(1));
  cage->Update();
  ASSERT_STREQ(cage->GetLastError(), "");
  vtkPolyData* source = cage->GetSourceOutput();
  double largest = 0.0;
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    source->GetPoint(i, a);
    sphere->GetPoint(i, b);
    largest = std::max({largest, std::abs(a[0] - b[0]), std::abs(a[1] - b[1])});
  }
  EXPECT_LT(largest, 1e-9);
  EXPECT_LT(fieldValue(source, "PartLandmarkResidualBefore", 0), 1e-12);
}
