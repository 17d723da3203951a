// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/HalfedgeTopology.h"

#include <algorithm>
#include <cstdint>
#include <sstream>

namespace densecorr
{

namespace
{
std::uint64_t undirectedKey(int a, int b)
{
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

/// The half-edges keyed by their undirected edge, in the order of std::sort
/// on (key, half-edge), but bucketed by the edge's larger vertex first, so
/// that only the few half-edges at one vertex are ever sorted together: a
/// sort of all of them took a third of the path cutter's time at a million
/// vertices, and the topology is built several times per mesh.
std::vector<std::pair<std::uint64_t, int>> sortedByEdge(
  const std::vector<std::uint64_t>& keyOfHalfedge, int vertexCount)
{
  std::vector<int> bucketStart(vertexCount + 1, 0);
  for (const std::uint64_t key : keyOfHalfedge)
  {
    ++bucketStart[(key >> 32) + 1];
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    bucketStart[v + 1] += bucketStart[v];
  }
  std::vector<std::pair<std::uint64_t, int>> keyed(keyOfHalfedge.size());
  std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (std::size_t h = 0; h < keyOfHalfedge.size(); ++h)
  {
    const std::uint64_t key = keyOfHalfedge[h];
    keyed[fill[key >> 32]++] = {key, static_cast<int>(h)};
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    std::sort(keyed.begin() + bucketStart[v], keyed.begin() + bucketStart[v + 1]);
  }
  return keyed;
}
} // namespace

HalfedgeTopology::HalfedgeTopology(const Triangles& triangles, int vertexCount)
  : triangles_(triangles)
  , opposite_(3 * triangles.rows(), -1)
  , outgoingOfVertex_(vertexCount, -1)
{
  const int halfedges = halfedgeCount();
  std::vector<std::uint64_t> keyOfHalfedge(halfedges);
  for (int h = 0; h < halfedges; ++h)
  {
    const int a = tail(h);
    const int b = head(h);
    if (a < 0 || b < 0 || a >= vertexCount || b >= vertexCount)
    {
      std::ostringstream message;
      message << "triangle " << face(h) << " refers to vertex "
              << (a < 0 || a >= vertexCount ? a : b) << ", but the mesh has " << vertexCount
              << " points";
      throw Error(message.str());
    }
    keyOfHalfedge[h] = undirectedKey(a, b);
  }
  const auto keyed = sortedByEdge(keyOfHalfedge, vertexCount);
  for (std::size_t i = 0; i < keyed.size();)
  {
    std::size_t j = i;
    while (j < keyed.size() && keyed[j].first == keyed[i].first)
    {
      ++j;
    }
    const int h = keyed[i].second;
    if (j - i > 2)
    {
      std::ostringstream message;
      message << "non-manifold edge (" << tail(h) << ", " << head(h) << "): shared by " << (j - i)
              << " triangles";
      throw Error(message.str());
    }
    if (j - i == 2)
    {
      const int g = keyed[i + 1].second;
      if (tail(h) == tail(g))
      {
        std::ostringstream message;
        message << "triangles " << face(h) << " and " << face(g)
                << " disagree on orientation along edge (" << tail(h) << ", " << head(h) << ")";
        throw Error(message.str());
      }
      opposite_[h] = g;
      opposite_[g] = h;
    }
    i = j;
  }
  for (int h = 0; h < halfedges; ++h)
  {
    int& out = outgoingOfVertex_[tail(h)];
    if (out < 0 || (opposite_[h] < 0 && opposite_[out] >= 0))
    {
      out = h;
    }
  }
}

int HalfedgeTopology::findHalfedge(int from, int to) const
{
  int found = -1;
  forEachOutgoing(from,
    [&](int h)
    {
      if (head(h) == to)
      {
        found = h;
      }
    });
  return found;
}

int HalfedgeTopology::fanSize(int v) const
{
  int count = 0;
  forEachOutgoing(v, [&](int) { ++count; });
  return count;
}

int HalfedgeTopology::labelComponents(Indices& componentOfFace) const
{
  const int faces = faceCount();
  componentOfFace.setConstant(faces, -1);
  int count = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < faces; ++seed)
  {
    if (componentOfFace[seed] >= 0)
    {
      continue;
    }
    componentOfFace[seed] = count;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const int twin = opposite_[halfedge(f, k)];
        if (twin >= 0 && componentOfFace[face(twin)] < 0)
        {
          componentOfFace[face(twin)] = count;
          stack.push_back(face(twin));
        }
      }
    }
    ++count;
  }
  return count;
}

std::vector<std::vector<int>> vertexNeighbours(const Triangles& F, int vertexCount)
{
  std::vector<std::vector<int>> around(vertexCount);
  for (int f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      around[F(f, k)].push_back(F(f, (k + 1) % 3));
      around[F(f, k)].push_back(F(f, (k + 2) % 3));
    }
  }
  for (auto& list : around)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return around;
}

} // namespace densecorr
