// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/DiskTopology.h"
#include "densecorr/HalfedgeTopology.h"

#include <gtest/gtest.h>

#include <set>

namespace
{
/// An n by m grid of squares in the plane, two triangles each.
densecorr::Triangles gridTriangles(int n, int m)
{
  densecorr::Triangles F(2 * n * m, 3);
  for (int j = 0, f = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int v = j * (n + 1) + i;
      F.row(f++) << v, v + 1, v + n + 2;
      F.row(f++) << v, v + n + 2, v + n + 1;
    }
  }
  return F;
}
} // namespace

TEST(DiskTopology, BoundaryLoopRunsWithTheTrianglesOnItsLeft)
{
  const int n = 5;
  const int m = 3;
  const densecorr::Triangles F = gridTriangles(n, m);
  const int vertexCount = (n + 1) * (m + 1);
  const densecorr::Indices loop = densecorr::diskBoundaryLoop(F, vertexCount);
  ASSERT_EQ(loop.size(), 2 * (n + m));
  EXPECT_EQ(std::set<int>(loop.data(), loop.data() + loop.size()).size(), 2u * (n + m));
  const densecorr::HalfedgeTopology topology(F, vertexCount);
  for (Eigen::Index i = 0; i < loop.size(); ++i)
  {
    // A boundary half-edge has its triangle on its left.
    const int h = topology.findHalfedge(loop[i], loop[(i + 1) % loop.size()]);
    ASSERT_GE(h, 0) << "vertices " << loop[i] << " and " << loop[(i + 1) % loop.size()];
    EXPECT_TRUE(topology.isBoundary(h));
  }
}

TEST(DiskTopology, SaysWhyAMeshIsNotADisk)
{
  const auto message = [](const densecorr::Triangles& F, int vertexCount) -> std::string
  {
    try
    {
      densecorr::diskBoundaryLoop(F, vertexCount);
    }
    catch (const densecorr::Error& error)
    {
      return error.what();
    }
    return "no error";
  };
  const densecorr::Triangles grid = gridTriangles(3, 3);
  EXPECT_NE(message(grid, 17).find("vertex 16 is used by no triangle"), std::string::npos);
  densecorr::Triangles repeated = grid;
  repeated(4, 1) = repeated(4, 0);
  EXPECT_NE(message(repeated, 16).find("uses a vertex twice"), std::string::npos);
  // Two triangles sharing only a vertex: a bow tie.
  densecorr::Triangles bowTie(2, 3);
  bowTie << 0, 1, 2, 0, 3, 4;
  EXPECT_NE(message(bowTie, 5).find("non-manifold"), std::string::npos);
  EXPECT_NE(message(densecorr::Triangles(0, 3), 0).find("no triangles"), std::string::npos);
}
