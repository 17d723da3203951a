// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the alignment stages: a flattened boundary that laps over
// itself, as a slit hand's spread fingers can, opened towards a circle.
#ifndef densecorr_OpenedBoundary_h
#define densecorr_OpenedBoundary_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// The closed polygon `corners` (#N by 2, counter-clockwise, turning once
/// round, as the boundary of a fold-free flattening does) with each corner's
/// turn blended towards a circle's: (1 - share) times its own turn plus
/// share times the turn a circle through the corners at the same spacing
/// has there. The edges keep their lengths and the first edge its
/// direction; the gap this leaves between the last corner and the first is
/// spread along the perimeter in proportion to arc length. A share of 0
/// gives the polygon back; 1 gives a convex one close to a circle.
Points2 openedPolygon(const Points2& corners, double share);

} // namespace densecorr

#endif
