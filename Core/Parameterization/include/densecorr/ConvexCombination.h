// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_ConvexCombination_h
#define densecorr_ConvexCombination_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// A convex-combination map of a disk onto a convex polygon (Tutte 1963,
/// Floater 2003): each free vertex lies at the mean of its neighbours with
/// Floater's mean value weights (tan(a/2) + tan(b/2)) / |edge|, taken from
/// the 3-D angles next to each edge. The weights are positive whatever the
/// triangles' shapes, so when `boundaryUV` runs round a convex polygon
/// counter-clockwise the map is one to one: no triangle folds, however far
/// the polygon is from the part's own shape. Mean value weights reproduce a
/// planar mesh exactly, so they follow the surface's own proportions where
/// the polygon allows.
///
/// V: #V by 3 positions; F: #F by 3 counter-clockwise triangles, one disk.
/// boundary: #B distinct vertices (every vertex of the boundary loop, the
///   rest free); boundaryUV: #B by 2, their positions.
/// Returns #V by 2 positions, the boundary exactly at boundaryUV.
/// Throws densecorr::Error on inconsistent sizes, a boundary vertex out of
/// range or repeated, or a free vertex that no triangle reaches.
Points2 convexCombinationMap(
  const Points& V, const Triangles& F, const Indices& boundary, const Points2& boundaryUV);

} // namespace densecorr

#endif
