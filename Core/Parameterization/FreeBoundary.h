// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core/Parameterization: the free-boundary reconstruction that
// both LSCM and ABF++ end with.
#ifndef densecorr_FreeBoundary_h
#define densecorr_FreeBoundary_h

#include "densecorr/Mesh.h"

namespace densecorr::detail
{

/// reconstructFromAngles pinning two far-apart boundary vertices at their 3-D
/// distance, then scaled so that the total planar area equals the 3-D area.
/// V: #V by 3; F: #F by 3; angles: 3 #F; boundary: the disk's boundary loop.
Points2 flattenFreeBoundary(
  const Points& V, const Triangles& F, const Eigen::VectorXd& angles, const Indices& boundary);

/// Total area of the 3-D triangles.
double surfaceArea(const Points& V, const Triangles& F);

} // namespace densecorr::detail

#endif
