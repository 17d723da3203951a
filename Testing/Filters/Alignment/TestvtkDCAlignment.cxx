// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 3, 4 and 4b on CGAL's sphere and ellipsoid (the sphere scaled by 0.4,
// 0.6, 1: a non-isometric pair), and the sphere mapped to itself.
#include "CageSplitPair.h"
#include "DenseCorrTestData.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCMapRefiner.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/Geometry.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <iostream>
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
/// The points a split added (after the input's) are new points as the cutter
/// makes them, and their input location is their 3-D position.
void expectSplitPointsOnTheInput(vtkPolyData* input, vtkPolyData* output)
{
  vtkPointData* points = output->GetPointData();
  vtkDataArray* original = points->GetArray("OriginalPointId");
  vtkDataArray* landmark = points->GetArray("LandmarkId");
  vtkDataArray* cell = points->GetArray("InputCellId");
  vtkDataArray* barycentric = points->GetArray("InputBarycentric");
  vtkDataArray* position = points->GetArray("Position3D");
  vtkDataArray* triangles = output->GetFieldData()->GetArray("InputTriangles");
  ASSERT_TRUE(original && landmark && cell && barycentric && position && triangles);
  const double size = input->GetLength();
  for (vtkIdType v = input->GetNumberOfPoints(); v < output->GetNumberOfPoints(); ++v)
  {
    EXPECT_EQ(original->GetComponent(v, 0), -1.0);
    EXPECT_EQ(landmark->GetComponent(v, 0), -1.0);
    const auto t = static_cast<vtkIdType>(cell->GetComponent(v, 0));
    double carried[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k)
    {
      const auto corner = static_cast<vtkIdType>(triangles->GetComponent(t, k));
      EXPECT_GE(barycentric->GetComponent(v, k), -1e-12);
      for (int i = 0; i < 3; ++i)
      {
        carried[i] += barycentric->GetComponent(v, k) * position->GetComponent(corner, i);
      }
    }
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(carried[i], position->GetComponent(v, i), 1e-9 * size);
    }
  }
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
  vtkIdType added = 0;
  for (vtkIdType p = 0; p < 2; ++p)
  {
    // Each half holds one interior landmark: a pole.
    EXPECT_EQ(fieldValue(source, "PartInteriorLandmarks", p), 1.0);
    EXPECT_LT(fieldValue(source, "PartLandmarkResidualAfter", p), 1e-9 * size);
    EXPECT_EQ(fieldValue(source, "PartCageFlipped", p), 0.0);
    EXPECT_EQ(fieldValue(source, "PartCageConverged", p), 1.0);
    EXPECT_GT(fieldValue(source, "PartCageTriangles", p), 0.0);
    EXPECT_EQ(fieldValue(source, "PartCageSteinerVertices", p), 0.0);
    added += static_cast<vtkIdType>(fieldValue(source, "PartCageSplitPoints", p));
  }
  // The points the splits added come after the source's own.
  ASSERT_EQ(source->GetNumberOfPoints(), pair.source->GetNumberOfPoints() + added);
  expectSplitPointsOnTheInput(pair.source, source);
  // No triangle folds in the plane.
  for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType count;
    source->GetCellPoints(c, count, ids);
    double a[3], b[3], d[3];
    source->GetPoint(ids[0], a);
    source->GetPoint(ids[1], b);
    source->GetPoint(ids[2], d);
    EXPECT_GT((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]), 0.0) << "cell " << c;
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

TEST(vtkDCCageDeformer, QuarterTurnedLandmarksSplitTrianglesIntoSoundNewPoints)
{
  // A coarse dome, one disk part on each side, whose four interior landmarks
  // the target has turned a quarter round: the cage must split triangles.
  densecorr::testing::CageSplitPair pair;
  pair.cage->Update();
  ASSERT_STREQ(pair.transfer->GetLastError(), "");
  ASSERT_STREQ(pair.cage->GetLastError(), "");
  vtkPolyData* input = pair.transfer->GetSourceOutput();
  vtkPolyData* source = pair.cage->GetSourceOutput();
  vtkDataArray* interior = source->GetFieldData()->GetArray("PartInteriorLandmarks");
  ASSERT_NE(interior, nullptr);
  ASSERT_EQ(interior->GetNumberOfTuples(), 1); // one disk part
  EXPECT_EQ(fieldValue(source, "PartInteriorLandmarks", 0), 4.0);
  EXPECT_GT(fieldValue(source, "PartCageSplitTriangles", 0), 0.0);
  const double added = fieldValue(source, "PartCageSplitPoints", 0);
  EXPECT_GT(added, 0.0);
  EXPECT_EQ(fieldValue(source, "PartCageFlipped", 0), 0.0);
  EXPECT_EQ(fieldValue(source, "PartCageConverged", 0), 1.0);
  EXPECT_LT(fieldValue(source, "PartLandmarkResidualAfter", 0), 1e-9 * source->GetLength());
  ASSERT_EQ(
    source->GetNumberOfPoints(), input->GetNumberOfPoints() + static_cast<vtkIdType>(added));
  EXPECT_GT(source->GetNumberOfCells(), input->GetNumberOfCells());
  densecorr::testing::expectSplitPointsOnTheInputMesh(pair.sourceMesh, input, source);
  // No triangle folds in the plane, the pieces included.
  for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
  {
    const vtkIdType* ids;
    vtkIdType count;
    source->GetCellPoints(c, count, ids);
    ASSERT_EQ(count, 3);
    double a[3], b[3], d[3];
    source->GetPoint(ids[0], a);
    source->GetPoint(ids[1], b);
    source->GetPoint(ids[2], d);
    EXPECT_GT((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]), 0.0) << "cell " << c;
  }
  // The interior landmarks sit on their partners in the plane.
  vtkPolyData* target = pair.cage->GetTargetOutput();
  for (std::size_t l = 0; l < 4; ++l)
  {
    double a[3], b[3];
    source->GetPoint(pair.sourceVertex[l], a);
    target->GetPoint(pair.targetVertex[l], b);
    EXPECT_NEAR(a[0], b[0], 1e-9 * source->GetLength()) << "l" << l;
    EXPECT_NEAR(a[1], b[1], 1e-9 * source->GetLength()) << "l" << l;
  }
  std::cout << "cage split " << fieldValue(source, "PartCageSplitTriangles", 0)
            << " triangles, adding " << added << " points to " << input->GetNumberOfPoints()
            << "\n";
}

namespace
{
TEST(vtkDCMapRefiner, SphereAndEllipsoidMapsLoseDistortionNotLandmarksNorFolds)
{
  const Pair pair = sphereAndEllipsoid();
  vtkNew<vtkDCBoundaryTransfer> transfer;
  transfer->SetSourceData(pair.source);
  transfer->SetTargetData(pair.target);
  vtkNew<vtkDCCageDeformer> cage;
  cage->SetSourceConnection(transfer->GetOutputPort(0));
  cage->SetTargetConnection(transfer->GetOutputPort(1));
  vtkNew<vtkDCMapRefiner> refiner;
  refiner->SetSourceConnection(cage->GetOutputPort(0));
  refiner->SetTargetConnection(cage->GetOutputPort(1));
  refiner->SetMaximumIterations(3);
  refiner->Update();
  ASSERT_STREQ(refiner->GetLastError(), "");
  vtkPolyData* aligned = cage->GetSourceOutput();
  vtkPolyData* source = refiner->GetSourceOutput();
  ASSERT_EQ(source->GetNumberOfPoints(), aligned->GetNumberOfPoints());
  for (vtkIdType p = 0; p < 2; ++p)
  {
    EXPECT_EQ(fieldValue(source, "PartRefined", p), 1.0);
    EXPECT_GE(fieldValue(source, "PartRefinementIterations", p), 1.0);
    EXPECT_LE(fieldValue(source, "PartRefinementIterations", p), 3.0);
    EXPECT_LT(
      fieldValue(source, "PartMapEnergyAfter", p), fieldValue(source, "PartMapEnergyBefore", p));
  }
  EXPECT_LT(fieldValue(source, "MapEnergyAfter", 0), fieldValue(source, "MapEnergyBefore", 0));
  for (const char* name : {"MapEnergy", "MapLogAreaScale", "MapConformalDistortion"})
  {
    vtkDataArray* array = source->GetCellData()->GetArray(name);
    ASSERT_NE(array, nullptr) << name;
    EXPECT_EQ(array->GetNumberOfTuples(), source->GetNumberOfCells()) << name;
  }
  EXPECT_GE(source->GetCellData()->GetArray("MapEnergy")->GetRange()[0], 4.0 - 1e-9);
  // The landmarks stay where the cage put them; most other points move.
  vtkDataArray* landmark = source->GetPointData()->GetArray("LandmarkId");
  ASSERT_NE(landmark, nullptr);
  vtkIdType moved = 0;
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    source->GetPoint(i, a);
    aligned->GetPoint(i, b);
    const bool same = a[0] == b[0] && a[1] == b[1];
    if (landmark->GetComponent(i, 0) >= 0)
    {
      EXPECT_TRUE(same) << "landmark point " << i;
    }
    moved += same ? 0 : 1;
  }
  EXPECT_GT(moved, source->GetNumberOfPoints() / 2);
  EXPECT_EQ(densecorr::countFlipped(densecorr::vtk::toTriangleMesh(source, "source").triangles,
              densecorr::vtk::planarPoints(source)),
    0);
  EXPECT_EQ(refiner->GetTargetOutput()->GetNumberOfPoints(), pair.target->GetNumberOfPoints());
  std::ostringstream print;
  refiner->Print(print);
  EXPECT_NE(print.str().find("MaximumIterations: 3"), std::string::npos);
  EXPECT_NE(print.str().find("RelativeDecrease: 0.01"), std::string::npos);
}

TEST(vtkDCMapRefiner, UnflattenedInputFailsNamingTheStageToRunFirst)
{
  vtkNew<vtkDCMapRefiner> refiner;
  refiner->SetSourceData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere")));
  refiner->SetTargetData(densecorr::vtk::readMesh(densecorr::testing::cgalMeshPath("sphere")));
  refiner->Update();
  EXPECT_NE(std::string(refiner->GetLastError()).find("PartId"), std::string::npos)
    << refiner->GetLastError();
}
} // namespace
