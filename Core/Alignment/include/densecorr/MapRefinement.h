// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MapRefinement_h
#define densecorr_MapRefinement_h

// FlatPart: the two parts the refinement reads.
#include "densecorr/BoundaryTransfer.h"

#include <functional>
#include <string>

namespace densecorr
{

/// How far the map of a source part onto its partner is from an isometry.
///
/// The map of a source triangle is the affine map from its 3-D shape onto
/// the 3-D triangle of its corners' images on the target (each corner's
/// planar position lifted through the target part's flattening), the target
/// part scaled to the source part's 3-D area, so that a pair of meshes of
/// different sizes is measured by shape alone; with s1 >= s2 the singular
/// values of its Jacobian:
/// - energy: the symmetric Dirichlet energy s1^2 + s2^2 + s1^-2 + s2^-2, 4
///   for an isometry, growing without bound as a triangle collapses or
///   blows up, the same for a map and its inverse;
/// - area distortion: |log(s1 s2)|, 0 where the map keeps area;
/// - conformal distortion: s1 / s2, 1 where it keeps angles.
/// Means and 90th percentiles are weighted by the source triangles' 3-D areas.
struct MapDistortion
{
  double energy = 0.0;
  double areaMean = 0.0;
  double areaP90 = 0.0;
  double conformalMean = 0.0;
  double conformalP90 = 0.0;
};

/// The same figures for each source triangle, with its 3-D area.
struct TriangleDistortion
{
  Eigen::VectorXd area;
  Eigen::VectorXd energy;
  /// log(s1 s2): negative where the map shrinks (its absolute value is the
  /// area distortion).
  Eigen::VectorXd logAreaScale;
  Eigen::VectorXd conformal;

  /// Area-weighted means and 90th percentiles.
  MapDistortion summary() const;
};

struct MapRefinementOptions
{
  /// Most Newton steps per part.
  int maximumIterations = 20;
  /// A part stops once a step lowers its energy by less than this fraction
  /// of what it has above an isometry's (4 per unit area): a fraction of the
  /// distortion left, whatever the pair's distortion is.
  double relativeDecrease = 1e-2;
  /// Called with the fraction of the most steps taken, in [0, 1].
  std::function<void(double)> progress;
};

struct MapRefinementResult
{
  /// #V by 2: the source part's planar positions after refinement.
  Points2 uv;
  TriangleDistortion before;
  TriangleDistortion after;
  /// Newton steps taken.
  int iterations = 0;
  /// Empty when the part was refined; otherwise why it was left as it was.
  std::string skipped;
  /// Whether it was left as it was for a reason the user should hear of (a
  /// fold), rather than for having nothing to move.
  bool skippedForFolds = false;
};

/// The distortion of the map that `source`'s planar positions define over
/// `target`'s flattening (both parts of one pair, aligned by stages 3-4).
TriangleDistortion measureMapDistortion(const FlatPart& source, const FlatPart& target);

/// The low-distortion refinement of one pair of parts (docs/METHOD.md):
/// moves the interior vertices of `source` (those neither on its boundary
/// nor landmarks) over `target`'s flattening to lower the map's symmetric
/// Dirichlet energy (MapDistortion), by Newton steps on the energy with each
/// triangle's Hessian projected onto the positive semi-definite matrices.
/// Every step is cut short of the first planar triangle it would invert
/// (Smith and Schaefer 2015) and then halved until the energy falls enough
/// (Armijo), so the part stays fold-free: a bijection onto the target part.
/// A part that starts with a folded triangle on either side, or without a
/// vertex free to move, is left as it is (`skipped` says why).
MapRefinementResult refineMap(
  const FlatPart& source, const FlatPart& target, const MapRefinementOptions& options = {});

} // namespace densecorr

#endif
