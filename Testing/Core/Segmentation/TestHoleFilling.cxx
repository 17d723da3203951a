// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/HoleFilling.h"
#include "densecorr/MeshValidation.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
using namespace densecorr;

/// The input's points and triangles stay first, unchanged and in order.
void expectInputFirst(const TriangleMesh& input, const FilledHoles& filled)
{
  ASSERT_EQ(filled.inputPoints, input.vertexCount());
  ASSERT_EQ(filled.inputTriangles, input.triangleCount());
  ASSERT_GE(filled.mesh.vertexCount(), input.vertexCount());
  EXPECT_EQ(filled.mesh.points.topRows(input.vertexCount()), input.points);
  EXPECT_EQ(filled.mesh.triangles.topRows(input.triangleCount()), input.triangles);
}

/// The mesh without the triangles whose centre lies within `radius` of point `at`.
TriangleMesh punched(const TriangleMesh& mesh, int at, double radius)
{
  std::vector<int> kept;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    Eigen::RowVector3d centre = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centre += mesh.points.row(mesh.triangles(f, k)) / 3.0;
    }
    if ((centre - mesh.points.row(at)).norm() > radius)
    {
      kept.push_back(f);
    }
  }
  TriangleMesh result;
  result.points = mesh.points;
  result.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    result.triangles.row(static_cast<Eigen::Index>(i)) = mesh.triangles.row(kept[i]);
  }
  return result;
}
} // namespace

TEST(HoleFilling, ElephantWithOneHundredAndSixHolesIsClosed)
{
  // CGAL's elephant with holes: 106 boundary loops of 6 to 78 edges.
  const TriangleMesh elephant = densecorr::testing::cgalMesh("elephant-with-holes");
  const MeshReport before = validateMesh(elephant);
  const FilledHoles filled = fillHoles(elephant, false);
  expectInputFirst(elephant, filled);
  EXPECT_EQ(static_cast<int>(filled.holeEdges.size()), before.boundaryLoops);
  const MeshReport after = validateMesh(filled.mesh);
  EXPECT_TRUE(after.usable());
  EXPECT_EQ(after.boundaryLoops, 0);
  EXPECT_EQ(after.degenerateTriangles, 0);
  EXPECT_EQ(after.nonManifoldVertices, 0);
  // Each hole closed by a disk: one more to the Euler characteristic.
  EXPECT_EQ(after.eulerCharacteristic, before.eulerCharacteristic + before.boundaryLoops);
  EXPECT_GT(filled.mesh.vertexCount(), elephant.vertexCount());
}

TEST(HoleFilling, ADiskKeepsItsRimAndLosesItsHoles)
{
  // The mannequin's head with two eye-sized holes: only those are closed.
  const TriangleMesh head = densecorr::testing::cgalMesh("mannequin-devil");
  const TriangleMesh holed = punched(punched(head, 100, 1.0), 6000, 1.2);
  ASSERT_EQ(validateMesh(holed).boundaryLoops, 3);
  const FilledHoles filled = fillHoles(holed, true);
  expectInputFirst(holed, filled);
  EXPECT_EQ(filled.holeEdges.size(), 2u);
  const MeshReport after = validateMesh(filled.mesh);
  EXPECT_EQ(after.boundaryLoops, 1);
  EXPECT_EQ(after.eulerCharacteristic, 1);
  EXPECT_EQ(after.genus, 0);

  const FilledHoles untouched = fillHoles(head, true);
  expectInputFirst(head, untouched);
  EXPECT_TRUE(untouched.holeEdges.empty());
  EXPECT_EQ(untouched.mesh.vertexCount(), head.vertexCount());
}
