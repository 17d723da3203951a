// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/DiskTopology.h"

#include "densecorr/HalfedgeTopology.h"

#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
void checkTriangles(const Triangles& F, int vertexCount)
{
  if (F.rows() == 0)
  {
    throw Error("the part has no triangles, so it is not a disk");
  }
  std::vector<int> uses(vertexCount, 0);
  for (int f = 0; f < F.rows(); ++f)
  {
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
    {
      std::ostringstream message;
      message << "triangle " << f << " uses a vertex twice (" << F(f, 0) << ", " << F(f, 1) << ", "
              << F(f, 2) << ")";
      throw Error(message.str());
    }
    for (int k = 0; k < 3; ++k)
    {
      if (F(f, k) >= 0 && F(f, k) < vertexCount)
      {
        ++uses[F(f, k)];
      }
    }
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    if (uses[v] == 0)
    {
      std::ostringstream message;
      message << "vertex " << v << " is used by no triangle; remove unused vertices first";
      throw Error(message.str());
    }
  }
}

int connectedComponentCount(const HalfedgeTopology& topology)
{
  Indices component;
  return topology.labelComponents(component);
}

void checkManifoldVertices(const HalfedgeTopology& topology, const Triangles& F)
{
  std::vector<int> uses(topology.vertexCount(), 0);
  for (int f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++uses[F(f, k)];
    }
  }
  for (int v = 0; v < topology.vertexCount(); ++v)
  {
    if (topology.fanSize(v) != uses[v])
    {
      std::ostringstream message;
      message << "vertex " << v << " is non-manifold: its " << uses[v]
              << " triangles form more than one fan";
      throw Error(message.str());
    }
  }
}

/// For the message only: the loops that `boundaryOut` (per vertex, its
/// outgoing boundary half-edge) strings the boundary into.
int boundaryLoopCount(const HalfedgeTopology& topology, const std::vector<int>& boundaryOut)
{
  std::vector<char> seen(topology.vertexCount(), 0);
  int loops = 0;
  for (int h = 0; h < topology.halfedgeCount(); ++h)
  {
    if (topology.isBoundary(h) && !seen[topology.tail(h)])
    {
      ++loops;
      for (int u = topology.tail(h); !seen[u]; u = topology.head(boundaryOut[u]))
      {
        seen[u] = 1;
      }
    }
  }
  return loops;
}

/// With one boundary loop, a disk is what has Euler characteristic 1.
void requireNoHandles(const HalfedgeTopology& topology, int boundaryHalfedges)
{
  const int edgeCount = (topology.halfedgeCount() + boundaryHalfedges) / 2;
  const int euler = topology.vertexCount() - edgeCount + topology.faceCount();
  if (euler != 1)
  {
    std::ostringstream message;
    message << "the part has one boundary loop but " << (1 - euler) / 2
            << " handle(s) (Euler characteristic " << euler << "); a disk has none";
    throw Error(message.str());
  }
}
} // namespace

Indices diskBoundaryLoop(const Triangles& F, int vertexCount)
{
  checkTriangles(F, vertexCount);
  const HalfedgeTopology topology(F, vertexCount);
  checkManifoldVertices(topology, F);
  const int components = connectedComponentCount(topology);
  if (components != 1)
  {
    std::ostringstream message;
    message << "the part has " << components << " connected components; a disk has one";
    throw Error(message.str());
  }

  // Each boundary vertex has one outgoing boundary half-edge (manifold), so
  // following head() from one visits a whole loop.
  std::vector<int> boundaryOut(vertexCount, -1);
  int boundaryHalfedges = 0;
  int start = -1;
  for (int h = 0; h < topology.halfedgeCount(); ++h)
  {
    if (topology.isBoundary(h))
    {
      boundaryOut[topology.tail(h)] = h;
      start = topology.tail(h);
      ++boundaryHalfedges;
    }
  }
  if (boundaryHalfedges == 0)
  {
    throw Error("the part is closed (it has no boundary); cut it open into disks first");
  }
  std::vector<int> loop;
  int v = start;
  do
  {
    loop.push_back(v);
    v = topology.head(boundaryOut[v]);
  } while (v != start);
  if (static_cast<int>(loop.size()) != boundaryHalfedges)
  {
    std::ostringstream message;
    message << "the part has " << boundaryLoopCount(topology, boundaryOut)
            << " boundary loops; a disk has exactly one";
    throw Error(message.str());
  }

  requireNoHandles(topology, boundaryHalfedges);
  return Eigen::Map<const Indices>(loop.data(), static_cast<Eigen::Index>(loop.size()));
}

} // namespace densecorr
