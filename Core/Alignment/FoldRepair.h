// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the alignment stages: undoing the few folds a planar map can
// leave, by local convex combinations.
#ifndef densecorr_FoldRepair_h
#define densecorr_FoldRepair_h

#include "densecorr/Mesh.h"

#include <limits>
#include <set>
#include <vector>

namespace densecorr
{

/// The corners of the triangles that isFlipped() at uv.
std::set<int> foldedCorners(const Triangles& F, const Points2& uv);

/// Relaxes the free vertices around folded triangles of `uv` towards the
/// average of their neighbours (a local Tutte embedding), growing the region
/// ring by ring, until nothing folds, the region stops growing or it has
/// grown `maxRings` rings, and keeps the state with the fewest folds met on
/// the way (never more than at the start). Returns the number of vertices
/// that state moved.
int repairFolds(const Triangles& F, Points2& uv, const std::vector<bool>& pinned,
  int maxRings = std::numeric_limits<int>::max());

} // namespace densecorr

#endif
