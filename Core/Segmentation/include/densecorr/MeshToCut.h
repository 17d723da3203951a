// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MeshToCut_h
#define densecorr_MeshToCut_h

#include "densecorr/Mesh.h"
#include "densecorr/PathCutter.h"

#include <vector>

namespace densecorr
{

/// What the closed paths cut when the input is a scan: the components that
/// hold landmarks (loose pieces without any have no partner to map to), with
/// their holes closed (fillHoles).
struct MeshToCut
{
  /// The mesh to give cutAlongPaths: every input point, then the patches';
  /// the kept input triangles in their order, then the patches'.
  TriangleMesh mesh;
  /// The landmarks resolved on `mesh`.
  CutInput landmarks;
  /// The input's triangles, all of them, then the patches': what the cut's
  /// triangles are carried back to.
  Triangles triangles;
  /// #F of `mesh`: the row of `triangles` of each triangle.
  Indices triangleOf;
  /// Points and triangles of the input: those beyond belong to the patches.
  int inputPoints = 0;
  int inputTriangles = 0;
  /// Boundary edges round each hole closed.
  std::vector<int> holeEdges;
  /// Components without a landmark, left out, and their triangles.
  int droppedComponents = 0;
  int droppedTriangles = 0;
};

/// The mesh to cut from `mesh` and the landmarks resolved on it (`input`,
/// from makeCutInput). Holes are closed when `fillHoles` is set: every loop
/// when there are closed paths, all but the longest when there are none.
MeshToCut meshToCut(const TriangleMesh& mesh, const CutInput& input, bool fillHoles);

/// Carries the triangle ids of a cut of `prepared.mesh` back to rows of
/// `prepared.triangles`, the input's own ids for the input's triangles.
void carryToInput(const MeshToCut& prepared, CutResult& cut);

} // namespace densecorr

#endif
