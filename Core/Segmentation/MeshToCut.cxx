// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MeshToCut.h"

#include "densecorr/HalfedgeTopology.h"
#include "densecorr/HoleFilling.h"

#include <algorithm>

namespace densecorr
{

namespace
{
/// Whether each component of `componentOfFace` holds a landmark (all of them
/// when there are no landmarks at all).
std::vector<char> landmarkedComponents(const HalfedgeTopology& topology,
  const Indices& componentOfFace, int components, const CutInput& input)
{
  std::vector<char> landmarked(components, input.landmarks.empty() ? 1 : 0);
  for (const SurfacePoint& p : input.landmarks)
  {
    const int face = p.isVertex()
      ? (topology.outgoing(p.vertex) >= 0 ? HalfedgeTopology::face(topology.outgoing(p.vertex))
                                          : -1)
      : p.triangle;
    if (face >= 0)
    {
      landmarked[componentOfFace[face]] = 1;
    }
  }
  return landmarked;
}

/// The triangles of the components that hold landmarks, in order; counts
/// the others in `prepared`.
std::vector<int> landmarkedTriangles(
  const TriangleMesh& mesh, const CutInput& input, MeshToCut& prepared)
{
  // The mesh is vertex-manifold (MeshValidation), so edge-connected
  // components are those of triangles sharing points.
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  Indices component;
  const int components = topology.labelComponents(component);
  const std::vector<char> landmarked = landmarkedComponents(topology, component, components, input);
  prepared.droppedComponents =
    static_cast<int>(std::count(landmarked.begin(), landmarked.end(), 0));
  std::vector<int> kept;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    if (landmarked[component[f]])
    {
      kept.push_back(f);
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
