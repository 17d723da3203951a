// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/HalfedgeTopology.h"

#include <gtest/gtest.h>

#include <set>

using densecorr::HalfedgeTopology;

TEST(HalfedgeTopology, ClosedMeshHasNoBoundaryAndFullFans)
{
  const auto mesh = densecorr::testing::cgalMesh("sphere");
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  std::vector<int> trianglesAtVertex(mesh.vertexCount(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++trianglesAtVertex[mesh.triangles(f, k)];
    }
  }
  for (int h = 0; h < topology.halfedgeCount(); ++h)
  {
    ASSERT_FALSE(topology.isBoundary(h));
    const int twin = topology.opposite(h);
    EXPECT_EQ(topology.opposite(twin), h);
    EXPECT_EQ(topology.tail(twin), topology.head(h));
    EXPECT_EQ(topology.head(twin), topology.tail(h));
  }
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    EXPECT_EQ(topology.fanSize(v), trianglesAtVertex[v]) << "vertex " << v;
  }
}

TEST(HalfedgeTopology, BoundaryFanStartsAtTheBoundary)
{
  // A square of two triangles: every vertex is on the boundary.
  densecorr::Triangles triangles(2, 3);
  triangles << 0, 1, 2, 0, 2, 3;
  const HalfedgeTopology topology(triangles, 4);
  EXPECT_TRUE(topology.isBoundaryVertex(0));
  EXPECT_EQ(topology.fanSize(0), 2);
  EXPECT_EQ(topology.fanSize(1), 1);
  std::set<int> neighbours;
  topology.forEachOutgoing(0, [&](int h) { neighbours.insert(topology.head(h)); });
  EXPECT_EQ(neighbours, (std::set<int>{1, 2}));
  EXPECT_GE(topology.findHalfedge(0, 2), 0);
  EXPECT_EQ(topology.findHalfedge(1, 3), -1);
}

TEST(HalfedgeTopology, RejectsNonManifoldAndMisorientedEdges)
{
  densecorr::Triangles fin(3, 3);
  fin << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(HalfedgeTopology(fin, 5), densecorr::Error);
  densecorr::Triangles flipped(2, 3);
  flipped << 0, 1, 2, 0, 1, 3;
  try
  {
    HalfedgeTopology(flipped, 4);
    FAIL() << "misoriented triangles accepted";
  }
  catch (const densecorr::Error& error)
  {
    EXPECT_NE(std::string(error.what()).find("orientation"), std::string::npos) << error.what();
  }
}
