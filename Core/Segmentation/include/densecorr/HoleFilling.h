// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_HoleFilling_h
#define densecorr_HoleFilling_h

#include "densecorr/Mesh.h"

#include <vector>

namespace densecorr
{

/// A mesh with its holes closed.
struct FilledHoles
{
  /// The input's points and triangles first, in their order, then each
  /// patch's new points and triangles.
  TriangleMesh mesh;
  /// Points and triangles of the input: those at and beyond these counts
  /// belong to the patches.
  int inputPoints = 0;
  int inputTriangles = 0;
  /// Boundary edges round each hole closed.
  std::vector<int> holeEdges;
};

/// Closes the holes of a scan-like mesh so that closed paths can cut it into
/// disks: each boundary loop is filled with CGAL's hole filling (Liepa 2003:
/// a minimal-area triangulation of the loop, refined to the density of the
/// triangles around it and faired to continue the surface smoothly). With
/// `keepLongest` the longest loop (in 3-D) stays open: a disk, such as a
/// face with eye holes, keeps its rim. A hole whose patch cannot be faired
/// keeps the refined patch unfaired.
///
/// mesh: a manifold, consistently oriented triangle mesh (else densecorr::Error).
FilledHoles fillHoles(const TriangleMesh& mesh, bool keepLongest);

} // namespace densecorr

#endif
