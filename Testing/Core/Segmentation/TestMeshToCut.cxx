// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/MeshToCut.h"
#include "densecorr/MeshValidation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace densecorr;

/// A loose piece of debris (a small sphere far off) ahead of a unit sphere
/// with a hole round its south pole, in one mesh: the debris' triangles
/// come first, so the sphere's have other ids in the mesh to cut.
TriangleMesh debrisThenHoledSphere()
{
  const auto debris = densecorr::testing::latitudeLongitudeSphere(6, 4,
    [](double t, double p)
    {
      return Eigen::RowVector3d(
        5.0 + 0.1 * std::sin(t) * std::cos(p), 0.1 * std::sin(t) * std::sin(p), 0.1 * std::cos(t));
    });
  const auto sphere = densecorr::testing::latitudeLongitudeSphere(24, 12,
    [](double t, double p) {
      return Eigen::RowVector3d(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    });
  TriangleMesh mesh;
  mesh.points.resize(debris.vertexCount() + sphere.vertexCount(), 3);
  mesh.points << debris.points, sphere.points;
  // The sphere without the fan round its south pole (vertex 1).
  std::vector<Eigen::RowVector3i> triangles;
  for (int f = 0; f < debris.triangleCount(); ++f)
  {
    triangles.push_back(debris.triangles.row(f));
  }
  for (int f = 0; f < sphere.triangleCount(); ++f)
  {
    if ((sphere.triangles.row(f).array() != 1).all())
    {
      triangles.push_back(sphere.triangles.row(f).array() + debris.vertexCount());
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(f)) = triangles[f];
  }
  return mesh;
}
} // namespace

TEST(MeshToCut, DebrisIsLeftOutAndHolesAreClosedWithIdsCarriedBack)
{
  const TriangleMesh mesh = debrisThenHoledSphere();
  const int debrisTriangles = 2 * 6 * 3;
  CutInput input;
  input.names = {"north", "on_a_face"};
  SurfacePoint north;
  north.vertex = 6 * 3 + 2; // the sphere's north pole
  SurfacePoint onFace;
  onFace.triangle = debrisTriangles + 100;
  onFace.barycentric = Eigen::Vector3d(0.2, 0.3, 0.5);
  input.landmarks = {north, onFace};
  input.closedPaths = {{0, 1}}; // with a path, every hole is closed

  const MeshToCut prepared = meshToCut(mesh, input, true);
  EXPECT_EQ(prepared.droppedComponents, 1);
  EXPECT_EQ(prepared.droppedTriangles, debrisTriangles);
  EXPECT_EQ(prepared.inputPoints, mesh.vertexCount());
  EXPECT_EQ(prepared.inputTriangles, mesh.triangleCount());
  ASSERT_EQ(prepared.holeEdges.size(), 1u);
  EXPECT_EQ(prepared.holeEdges[0], 24);
  // The sphere is closed again; the debris is not in it.
  const MeshReport report = validateMesh(prepared.mesh);
  EXPECT_EQ(report.boundaryLoops, 0);
  EXPECT_EQ(report.eulerCharacteristic, 2);
  EXPECT_EQ(report.unreferencedPoints, 6 * 3 + 2 + 1); // the debris and the south pole
  // Every triangle of the mesh to cut is carried to its own row.
  ASSERT_EQ(prepared.triangleOf.size(), prepared.mesh.triangleCount());
  for (int f = 0; f < prepared.mesh.triangleCount(); ++f)
  {
    EXPECT_EQ(prepared.triangles.row(prepared.triangleOf[f]), prepared.mesh.triangles.row(f))
      << "triangle " << f;
    EXPECT_EQ(
      prepared.triangleOf[f] >= mesh.triangleCount(), f >= mesh.triangleCount() - debrisTriangles);
  }
  EXPECT_EQ(prepared.triangles.topRows(mesh.triangleCount()), mesh.triangles);
  // The face landmark moved with its triangle.
  const int moved = prepared.landmarks.landmarks[1].triangle;
  EXPECT_EQ(prepared.triangleOf[moved], onFace.triangle);

  CutResult cut;
  cut.inputTriangleOfTriangle =
    Indices::LinSpaced(prepared.mesh.triangleCount(), 0, prepared.mesh.triangleCount() - 1);
  cut.inputTriangle = Indices::Constant(3, moved);
  cut.inputTriangle[2] = -1;
  carryToInput(prepared, cut);
  EXPECT_EQ(cut.inputTriangleOfTriangle, prepared.triangleOf);
  EXPECT_EQ(cut.inputTriangle[0], onFace.triangle);
  EXPECT_EQ(cut.inputTriangle[2], -1);
}

TEST(MeshToCut, WithoutFillingHolesStayOpen)
{
  const TriangleMesh mesh = debrisThenHoledSphere();
  CutInput input;
  input.names = {"north"};
  SurfacePoint north;
  north.vertex = 6 * 3 + 2;
  input.landmarks = {north};
  const MeshToCut prepared = meshToCut(mesh, input, false);
  EXPECT_TRUE(prepared.holeEdges.empty());
  EXPECT_EQ(validateMesh(prepared.mesh).boundaryLoops, 1);
  EXPECT_EQ(prepared.triangles, mesh.triangles);
}
