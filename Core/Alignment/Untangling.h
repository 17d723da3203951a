// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the alignment stages: a planar map with a pinned boundary made
// fold-free where local repair cannot, as at the reflex corners of a
// boundary that is not convex.
#ifndef densecorr_Untangling_h
#define densecorr_Untangling_h

#include "densecorr/Mesh.h"

#include <vector>

namespace densecorr
{

/// Moves the free vertices of `uv` to unfold its triangles, keeping the
/// pinned ones, by the method of Garanzha, Kaporin, Kudryavtseva, Protais,
/// Ray and Sokolov, "Foldover-free maps in 50 lines of code" (SIGGRAPH
/// 2021): a sequence of minimisations of a distortion energy whose barrier
/// on the triangles' areas is regularised by a parameter that the sequence
/// drives to 0, so that it starts from a folded map and ends, where the
/// pinned boundary admits one, at a fold-free map of low distortion with
/// respect to `shape` (#V by 2, a fold-free flattening of the same
/// triangles: their shapes are what the map keeps).
/// Returns the number of triangles still flipped (countFlipped); uv is
/// changed only when that is 0.
int untangle(
  const Triangles& F, const Points2& shape, const std::vector<bool>& pinned, Points2& uv);

} // namespace densecorr

#endif
