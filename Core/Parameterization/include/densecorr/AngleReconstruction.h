// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_AngleReconstruction_h
#define densecorr_AngleReconstruction_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// The corner angles of a mesh in radians.
///
/// V: #V by 3 positions; F: #F by 3 triangles.
/// Returns 3 #F angles, corner k of face f at 3f + k. A corner whose edges
/// are not both of positive length has no angle of its own: it gets an equal
/// share of what the triangle's well-defined angles leave of pi, so every
/// triangle's angles still sum to pi.
Eigen::VectorXd cornerAngles(const Points& V, const Triangles& F);

/// Planar positions whose triangles best match given angles, with some
/// vertices fixed: the least-squares conformal energy (LSCM, Levy et al.
/// 2002) of the triangles whose shapes the angles define, as ABF++ (Sheffer
/// et al. 2005, section 5) reconstructs a flattening from its angles. The
/// energy is intrinsic (each triangle's term is its conformal distortion,
/// whichever corner is taken first), so a set of angles that is exactly
/// planar is reproduced exactly, up to a similarity fixed by the pins.
///
/// F: #F by 3 counter-clockwise triangles over #V = F.maxCoeff() + 1 vertices.
/// angles: 3 #F, corner k of face f at 3f + k, radians; angles are clamped to
///   [1e-6, pi - 1e-6] so that needle triangles keep a finite weight.
/// pinned: #P >= 2 distinct vertex indices; pinnedUV: #P by 2, their positions.
/// Returns #V by 2 positions; pinned vertices are exactly at pinnedUV.
/// Throws densecorr::Error on inconsistent sizes, fewer than two pins, pins
/// out of range, repeated or all at one point, a free vertex that no
/// triangle uses, or a system the sparse Cholesky cannot factorize.
Points2 reconstructFromAngles(const Triangles& F, const Eigen::VectorXd& angles,
  const Indices& pinned, const Points2& pinnedUV);

/// Least-squares conformal map with a free boundary (Levy et al. 2002): the
/// reconstruction above from the 3-D angles, pinning the two boundary vertices
/// farthest apart (approximately: two sweeps). The result is scaled so that
/// its total area equals the 3-D area.
///
/// V: #V by 3; F: #F by 3, a topological disk (else densecorr::Error, see
/// diskBoundaryLoop). Returns #V by 2.
Points2 flattenLSCM(const Points& V, const Triangles& F);

} // namespace densecorr

#endif
