// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Distortion_h
#define densecorr_Distortion_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// How far a flattening is from an isometry.
struct Distortion
{
  /// #F: per-face texture stretch of Sander et al. 2001. With s1 >= s2 the
  /// singular values of the Jacobian of the affine map from the planar
  /// triangle to the 3-D triangle, stretchL2 = sqrt((s1^2 + s2^2) / 2) and
  /// stretchLinf = s1. Infinite for a planar triangle of zero area. For a
  /// flipped triangle they are those of its mirror image: flips are counted
  /// in flippedCount, not hidden in the stretch.
  Eigen::VectorXd faceStretchL2;
  Eigen::VectorXd faceStretchLinf;
  /// sqrt(sum_f L2_f^2 A_f / sum_f A_f) over 3-D areas A_f; 1 for an isometry.
  double stretchL2 = 0.0;
  /// max_f Linf_f; 1 for an isometry.
  double stretchLinf = 0.0;
  /// Mean and largest |planar angle - 3-D angle| over all corners, radians.
  double angleErrorMean = 0.0;
  double angleErrorMax = 0.0;
  /// Planar triangles that are not strictly counter-clockwise, decided
  /// exactly: countFlipped() (Geometry.h), the one fold count of densecorr,
  /// so a zero-area triangle counts here too.
  int flippedCount = 0;
  /// Planar triangles with |area| <= relativeEpsilon times the mean planar
  /// area, flipped or not: a tolerance band that tells slivers apart from
  /// folds, kept beside flippedCount rather than inside it.
  int degenerateCount = 0;
  /// The factor the planar positions were multiplied by before measuring.
  double uvScale = 1.0;
};

/// Measures the distortion of a flattening.
///
/// The planar positions are first scaled about the origin so that the total
/// planar area (sum of |signed areas|) equals the total 3-D area, so that the
/// stretch measures shape only: an isometry up to scale gives exactly 1, and
/// any other map more than 1 in stretchL2.
///
/// V: #V by 3; F: #F by 3; uv: #V by 2; relativeEpsilon: the degenerate
/// threshold, relative to the mean planar triangle area.
Distortion measureDistortion(
  const Points& V, const Triangles& F, const Points2& uv, double relativeEpsilon = 1e-12);

} // namespace densecorr

#endif
