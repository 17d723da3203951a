// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "SyntheticMeshes.h"
#include "densecorr/ConvexCombination.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Geometry.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using namespace densecorr;
using densecorr::pi;

int flippedTriangles(const Triangles& F, const Points2& uv)
{
  int flipped = 0;
  for (int f = 0; f < F.rows(); ++f)
  {
    const Eigen::RowVector2d a = uv.row(F(f, 1)) - uv.row(F(f, 0));
    const Eigen::RowVector2d b = uv.row(F(f, 2)) - uv.row(F(f, 0));
    flipped += a.x() * b.y() - a.y() * b.x() <= 0.0 ? 1 : 0;
  }
  return flipped;
}

/// The boundary loop of a disk mesh placed round the unit circle, the
/// fraction `crowded` of its vertices squeezed into the arc [0, squeeze].
Points2 onCircle(const Indices& loop, double crowded, double squeeze)
{
  const auto count = static_cast<double>(loop.size());
  const int inArc = static_cast<int>(crowded * count);
  Points2 circle(loop.size(), 2);
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    const double angle = i < inArc
      ? squeeze * static_cast<double>(i) / inArc
      : squeeze + (2.0 * pi - squeeze) * static_cast<double>(i - inArc) / (count - inArc);
    circle.row(i) << std::cos(angle), std::sin(angle);
  }
  return circle;
}

/// Maps a CGAL demo mesh that is a disk onto the circle: nothing may fold,
/// and the boundary sits where it was put.
void expectUnfoldedOnCircle(const std::string& name, double crowded, double squeeze)
{
  const TriangleMesh mesh = densecorr::testing::cgalMesh(name);
  const Indices loop = diskBoundaryLoop(mesh.triangles, mesh.vertexCount());
  const Points2 circle = onCircle(loop, crowded, squeeze);
  const Points2 uv = convexCombinationMap(mesh.points, mesh.triangles, loop, circle);
  EXPECT_EQ(flippedTriangles(mesh.triangles, uv), 0) << name;
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    EXPECT_EQ(uv.row(loop[i]), circle.row(i)) << name << ": boundary vertex " << loop[i];
  }
  EXPECT_LT(uv.rowwise().norm().maxCoeff(), 1.0 + 1e-12) << name;
}
} // namespace

TEST(ConvexCombination, APlanarMeshComesBackFromItsOwnConvexBoundary)
{
  // Mean value weights reproduce a planar mesh: the jittered grid is
  // returned exactly when its square boundary is kept.
  TriangleMesh mesh = densecorr::testing::grid(9, 7, 0.1);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const int i = v % 10;
    const int j = v / 10;
    if (i > 0 && i < 9 && j > 0 && j < 7)
    {
      mesh.points(v, 0) += 0.03 * std::sin(1.7 * v);
      mesh.points(v, 1) += 0.03 * std::cos(2.3 * v);
    }
  }
  const Indices loop = diskBoundaryLoop(mesh.triangles, mesh.vertexCount());
  Points2 boundaryUV(loop.size(), 2);
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    boundaryUV.row(i) = mesh.points.row(loop[i]).leftCols<2>();
  }
  const Points2 uv = convexCombinationMap(mesh.points, mesh.triangles, loop, boundaryUV);
  EXPECT_LT((uv - mesh.points.leftCols<2>()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ConvexCombination, RealDisksGoOntoACircleUnfoldedHoweverTheBoundaryIsSpaced)
{
  // The mannequin's face with its sliver ears; the mushroom's cap on a stem
  // (a protrusion that shrinks towards the boundary). Evenly spaced, then
  // with 90% of the boundary crowded into a tenth of a radian.
  for (const char* name : {"mannequin-devil", "mushroom"})
  {
    expectUnfoldedOnCircle(name, 0.0, 0.0);
    expectUnfoldedOnCircle(name, 0.9, 0.1);
  }
}

TEST(ConvexCombination, ARepeatedBoundaryVertexIsAnError)
{
  const TriangleMesh mesh = densecorr::testing::grid(3, 3, 1.0);
  Indices loop = diskBoundaryLoop(mesh.triangles, mesh.vertexCount());
  loop[1] = loop[0];
  try
  {
    convexCombinationMap(mesh.points, mesh.triangles, loop, onCircle(loop, 0.0, 0.0));
    FAIL() << "a repeated boundary vertex was accepted";
  }
  catch (const Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("repeated"), std::string::npos) << error.what();
  }
}
