// SPDX-License-Identifier: GPL-3.0-or-later
// A synthetic pair that the cage deformer can only align by splitting part
// triangles, run through the real filters (cutter, ABF flattener, boundary
// transfer, cage deformer), and the checks of what the splits added.
#ifndef CageSplitPair_h
#define CageSplitPair_h

#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "vtkDCABFFlattener.h"
#include "vtkDCBoundaryTransfer.h"
#include "vtkDCCageDeformer.h"
#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace densecorr::testing
{

/// Both sides are one coarse disk: the unit square as an 8 by 8 grid, lifted
/// to a shallow dome (so that the 3-D positions are not the plane's), with
/// four boundary landmarks (the corners, tying the boundaries together) and four
/// interior landmarks a quarter of the way out from the centre. On the
/// target each interior landmark sits a quarter round further (the source's
/// l0, l1, l2, l3 at 0, 90, 180, 270 degrees; the target's at 90, 180, 270,
/// 0): the cage spans the landmarks and the centre, and the twist folds the
/// triangles that lie across its edges unless they are split, as in the
/// Core test's "coarse 8x8 grid, 4 landmarks turned a quarter round" case.
struct CageSplitPair
{
  vtkSmartPointer<vtkPolyData> sourceMesh, targetMesh;
  /// The source landmarks' vertices in the order l0..l3, then the corners c0..c3;
  /// `targetVertex` their partners.
  std::vector<vtkIdType> sourceVertex, targetVertex;
  vtkNew<vtkDCPathCutter> sourceCutter, targetCutter;
  vtkNew<vtkDCABFFlattener> sourceFlattener, targetFlattener;
  vtkNew<vtkDCBoundaryTransfer> transfer;
  vtkNew<vtkDCCageDeformer> cage;

  CageSplitPair()
  {
    constexpr int n = 8;
    TriangleMesh dome = grid(n, n, 1.0 / n);
    for (Eigen::Index v = 0; v < dome.points.rows(); ++v)
    {
      const double x = dome.points(v, 0), y = dome.points(v, 1);
      dome.points(v, 2) = 0.2 * (x * (1.0 - x) + y * (1.0 - y));
    }
    sourceMesh = vtk::toPolyData(dome);
    targetMesh = vtk::toPolyData(dome);
    auto vertex = [](int i, int j) { return static_cast<vtkIdType>(j * (n + 1) + i); };
    // 0, 90, 180, 270 degrees at radius 2 cells round the centre (4, 4).
    const vtkIdType around[4] = {vertex(6, 4), vertex(4, 6), vertex(2, 4), vertex(4, 2)};
    std::ostringstream text;
    text << R"({"format": "densecorr-landmarks", "version": 1, "landmarks": [)";
    for (int l = 0; l < 4; ++l)
    {
      sourceVertex.push_back(around[l]);
      targetVertex.push_back(around[(l + 1) % 4]);
      text << R"({"name": "l)" << l << R"(", "source": {"vertex": )" << around[l]
           << R"(}, "target": {"vertex": )" << around[(l + 1) % 4] << "}}, ";
    }
    // The four corners, counter-clockwise: on both sides the same boundary.
    const vtkIdType corners[4] = {vertex(0, 0), vertex(n, 0), vertex(n, n), vertex(0, n)};
    for (int c = 0; c < 4; ++c)
    {
      sourceVertex.push_back(corners[c]);
      targetVertex.push_back(corners[c]);
      text << (c ? ", " : "") << R"({"name": "c)" << c << R"(", "source": {"vertex": )"
           << corners[c] << R"(}, "target": {"vertex": )" << corners[c] << "}}";
    }
    text << R"(], "closed_paths": []})";
    const std::string landmarks = outputPath("cage_split.landmarks.json");
    std::ofstream(landmarks) << text.str();

    sourceCutter->SetInputData(sourceMesh);
    sourceCutter->SetLandmarkFileName(landmarks.c_str());
    sourceCutter->SetSideToSource();
    targetCutter->SetInputData(targetMesh);
    targetCutter->SetLandmarkFileName(landmarks.c_str());
    targetCutter->SetSideToTarget();
    sourceFlattener->SetInputConnection(sourceCutter->GetOutputPort(0));
    targetFlattener->SetInputConnection(targetCutter->GetOutputPort(0));
    transfer->SetSourceConnection(sourceFlattener->GetOutputPort(0));
    transfer->SetTargetConnection(targetFlattener->GetOutputPort(0));
    cage->SetSourceConnection(transfer->GetOutputPort(0));
    cage->SetTargetConnection(transfer->GetOutputPort(1));
  }
};

/// The points the cage's splits added to `output` (after the cage input's
/// own) carry every point array of `input` and are new points on the input
/// mesh `mesh`: OriginalPointId and LandmarkId -1, an UncutPointId of their
/// own above every input one, InputCellId a triangle of `mesh` and
/// InputBarycentric convex weights on it that give their Position3D.
inline void expectSplitPointsOnTheInputMesh(
  vtkPolyData* mesh, vtkPolyData* input, vtkPolyData* output)
{
  const vtkIdType own = input->GetNumberOfPoints();
  const vtkIdType all = output->GetNumberOfPoints();
  ASSERT_GE(all, own);
  vtkPointData* inputData = input->GetPointData();
  vtkPointData* outputData = output->GetPointData();
  for (int a = 0; a < inputData->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* from = inputData->GetArray(a);
    ASSERT_NE(from, nullptr);
    vtkDataArray* to = outputData->GetArray(from->GetName());
    ASSERT_NE(to, nullptr) << "point array '" << from->GetName() << "' lost";
    EXPECT_EQ(to->GetNumberOfTuples(), all) << from->GetName();
    EXPECT_EQ(to->GetNumberOfComponents(), from->GetNumberOfComponents()) << from->GetName();
    EXPECT_EQ(to->GetDataType(), from->GetDataType()) << from->GetName();
  }
  vtkDataArray* original = outputData->GetArray("OriginalPointId");
  vtkDataArray* landmark = outputData->GetArray("LandmarkId");
  vtkDataArray* uncut = outputData->GetArray("UncutPointId");
  vtkDataArray* cell = outputData->GetArray("InputCellId");
  vtkDataArray* barycentric = outputData->GetArray("InputBarycentric");
  vtkDataArray* position = outputData->GetArray("Position3D");
  vtkDataArray* inputUncut = inputData->GetArray("UncutPointId");
  ASSERT_TRUE(original && landmark && uncut && cell && barycentric && position && inputUncut);
  const double largestInputUncut = inputUncut->GetRange(0)[1];
  const double size = mesh->GetLength();
  std::set<double> uncutIds;
  for (vtkIdType v = own; v < all; ++v)
  {
    EXPECT_EQ(original->GetComponent(v, 0), -1.0) << "point " << v;
    EXPECT_EQ(landmark->GetComponent(v, 0), -1.0) << "point " << v;
    const double id = uncut->GetComponent(v, 0);
    EXPECT_GT(id, largestInputUncut) << "point " << v;
    EXPECT_TRUE(uncutIds.insert(id).second) << "point " << v << ": UncutPointId " << id << " twice";
    const auto t = static_cast<vtkIdType>(cell->GetComponent(v, 0));
    ASSERT_GE(t, 0) << "point " << v;
    ASSERT_LT(t, mesh->GetNumberOfCells()) << "point " << v;
    const vtkIdType* corners;
    vtkIdType count;
    mesh->GetCellPoints(t, count, corners);
    ASSERT_EQ(count, 3);
    double sum = 0.0;
    double carried[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k)
    {
      const double weight = barycentric->GetComponent(v, k);
      EXPECT_GE(weight, 0.0) << "point " << v;
      sum += weight;
      double corner[3];
      mesh->GetPoint(corners[k], corner);
      for (int i = 0; i < 3; ++i)
      {
        carried[i] += weight * corner[i];
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << "point " << v;
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(carried[i], position->GetComponent(v, i), 1e-9 * size) << "point " << v;
    }
  }
}

} // namespace densecorr::testing

#endif
