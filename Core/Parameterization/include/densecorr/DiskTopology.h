// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_DiskTopology_h
#define densecorr_DiskTopology_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// The boundary of a topological disk, in order.
///
/// F: #F by 3 counter-clockwise triangles; vertexCount: #V.
/// Returns the #B boundary vertices, each followed by the next one along the
/// boundary with the triangles on its left, so that the loop runs
/// counter-clockwise in any orientation-preserving flattening.
/// Throws densecorr::Error saying why the mesh is not a disk: an unused vertex,
/// a triangle using a vertex twice, a non-manifold edge or vertex, several
/// connected components, no boundary, several boundary loops, or handles.
Indices diskBoundaryLoop(const Triangles& F, int vertexCount);

} // namespace densecorr

#endif
