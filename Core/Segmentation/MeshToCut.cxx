// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MeshToCut.h"

#include "densecorr/HoleFilling.h"

#include <algorithm>
#include <numeric>

namespace densecorr
{

namespace
{
/// The connected component (of triangles sharing points) of each triangle.
std::vector<int> triangleComponents(const TriangleMesh& mesh)
{
  std::vector<int> parent(mesh.vertexCount());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 1; k < 3; ++k)
    {
      parent[root(mesh.triangles(f, k))] = root(mesh.triangles(f, 0));
    }
  }
  std::vector<int> component(mesh.triangleCount());
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    component[f] = root(mesh.triangles(f, 0));
  }
  return component;
}

/// Whether each component root holds a landmark.
std::vector<char> landmarkedRoots(
  const TriangleMesh& mesh, const std::vector<int>& component, const CutInput& input)
{
  std::vector<int> rootOfVertex(mesh.vertexCount(), -1);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      rootOfVertex[mesh.triangles(f, k)] = component[f];
    }
  }
  std::vector<char> landmarked(mesh.vertexCount(), 0);
  if (input.landmarks.empty())
  {
    std::fill(landmarked.begin(), landmarked.end(), 1);
  }
  for (const SurfacePoint& p : input.landmarks)
  {
    const int root = p.isVertex() ? rootOfVertex[p.vertex] : component[p.triangle];
    if (root >= 0)
    {
      landmarked[root] = 1;
    }
  }
  return landmarked;
}

/// The triangles of the components that hold landmarks, in order; counts
/// the others in `prepared`.
std::vector<int> landmarkedTriangles(
  const TriangleMesh& mesh, const CutInput& input, MeshToCut& prepared)
{
  const std::vector<int> component = triangleComponents(mesh);
  const std::vector<char> landmarked = landmarkedRoots(mesh, component, input);
  std::vector<int> kept;
  std::vector<char> droppedRoot(mesh.vertexCount(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    if (landmarked[component[f]])
    {
      kept.push_back(f);
    }
    else if (!droppedRoot[component[f]])
    {
      droppedRoot[component[f]] = 1;
      ++prepared.droppedComponents;
    }
  }
  prepared.droppedTriangles = mesh.triangleCount() - static_cast<int>(kept.size());
  return kept;
}
} // namespace

MeshToCut meshToCut(const TriangleMesh& mesh, const CutInput& input, bool fillHoles)
{
  MeshToCut prepared;
  prepared.inputPoints = mesh.vertexCount();
  prepared.inputTriangles = mesh.triangleCount();
  prepared.landmarks = input;

  const std::vector<int> kept = landmarkedTriangles(mesh, input, prepared);
  std::vector<int> keptIndex(mesh.triangleCount(), -1);
  TriangleMesh landmarkedPart;
  landmarkedPart.points = mesh.points;
  landmarkedPart.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    keptIndex[kept[i]] = static_cast<int>(i);
    landmarkedPart.triangles.row(static_cast<Eigen::Index>(i)) = mesh.triangles.row(kept[i]);
  }
  for (SurfacePoint& p : prepared.landmarks.landmarks)
  {
    p.triangle = p.triangle >= 0 ? keptIndex[p.triangle] : -1;
  }

  FilledHoles filled;
  if (fillHoles)
  {
    filled = densecorr::fillHoles(landmarkedPart, input.closedPaths.empty());
  }
  else
  {
    filled.mesh = landmarkedPart;
    filled.inputTriangles = landmarkedPart.triangleCount();
  }
  prepared.mesh = std::move(filled.mesh);
  prepared.holeEdges = std::move(filled.holeEdges);
  const int patches = prepared.mesh.triangleCount() - filled.inputTriangles;
  prepared.triangles.resize(mesh.triangleCount() + patches, 3);
  prepared.triangles.topRows(mesh.triangleCount()) = mesh.triangles;
  prepared.triangles.bottomRows(patches) = prepared.mesh.triangles.bottomRows(patches);
  prepared.triangleOf.resize(prepared.mesh.triangleCount());
  for (int f = 0; f < prepared.mesh.triangleCount(); ++f)
  {
    prepared.triangleOf[f] =
      f < filled.inputTriangles ? kept[f] : mesh.triangleCount() + f - filled.inputTriangles;
  }
  return prepared;
}

void carryToInput(const MeshToCut& prepared, CutResult& cut)
{
  for (Indices* ids : {&cut.inputTriangleOfTriangle, &cut.inputTriangle})
  {
    for (Eigen::Index i = 0; i < ids->size(); ++i)
    {
      if ((*ids)[i] >= 0)
      {
        (*ids)[i] = prepared.triangleOf[(*ids)[i]];
      }
    }
  }
}

} // namespace densecorr
