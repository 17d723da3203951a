// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core/Parameterization: the free-boundary reconstruction that
// both LSCM and ABF++ end with.
#ifndef densecorr_FreeBoundary_h
#define densecorr_FreeBoundary_h

#include "densecorr/Mesh.h"

#include <vector>

namespace densecorr::detail
{

/// densecorr::reconstructFromAngles, its system factorised in vertexOrder
/// (see vertexOrdering) restricted to the free vertices, or in an order of
/// its own when vertexOrder is empty.
Points2 reconstructFromAngles(const Triangles& F, const Eigen::VectorXd& angles,
  const Indices& pinned, const Points2& pinnedUV, const std::vector<int>& vertexOrder);

/// reconstructFromAngles pinning two far-apart boundary vertices at their 3-D
/// distance, then scaled so that the total planar area equals the 3-D area.
/// V: #V by 3; F: #F by 3; angles: 3 #F; boundary: the disk's boundary loop;
/// vertexOrder: as for reconstructFromAngles.
Points2 flattenFreeBoundary(const Points& V, const Triangles& F, const Eigen::VectorXd& angles,
  const Indices& boundary, const std::vector<int>& vertexOrder);

} // namespace densecorr::detail

#endif
