// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_ABF_h
#define densecorr_ABF_h

#include "densecorr/Geometry.h"
#include "densecorr/Mesh.h"

#include <functional>
#include <string>

namespace densecorr
{

/// Settings of flattenABF.
struct ABFOptions
{
  /// Newton iterations at most. 0 skips the optimisation: unless the 3-D
  /// angles already satisfy the constraints (a planar part), the result is
  /// then the better of the optimal angles' reconstruction and LSCM.
  int maxIterations = 20;
  /// Converged when every constraint residual is at most this: triangle and
  /// planarity sums in radians, wheel conditions as the log of the ratio of
  /// sine products (a relative error in edge lengths) ...
  double constraintTolerance = 1e-6;
  /// ... and the energy is stationary: every entry of the gradient of the
  /// Lagrangian with respect to the angles, divided by the energy's second
  /// derivative 2 / beta^2 (so: the angle change it asks for, in radians), is
  /// at most this.
  ///
  /// Newton converges quadratically here, so these moved the flattening of a
  /// 100k-triangle part by at most 3e-8 of its size against 1e-9 and 1e-6,
  /// with 4 iterations instead of 6.
  double stationarityTolerance = 1e-3;
  /// Also converged when only a few stray corners miss these tolerances: at
  /// most this share of the constraints and of the angles, each by at most
  /// strayConstraintTolerance and strayStationarityTolerance. On parts of
  /// fewer than 100,000 constraints, none may.
  ///
  /// Where an angle is far below its optimal one (0.19 degrees against 1 on
  /// a million-vertex part) or its vertex's wheel barely depends on its
  /// angles, Newton converges only linearly there. One such corner held a
  /// 1M-triangle part for 9 iterations instead of 5 and a 537k-triangle one
  /// for 20 (unconverged) instead of 7, which moved the flattening by at
  /// most 7e-5 of its size (mean 2e-5).
  double strayShare = 1e-5;
  double strayConstraintTolerance = 1e-3;
  double strayStationarityTolerance = 1e-2;
  /// The optimal angles are clamped into [minimumAngle, maximumAngle]
  /// (radians), so that needles and caps get bounded weights 1/angle^2.
  double minimumAngle = pi / 180.0;
  double maximumAngle = pi * 179.0 / 180.0;
  /// Called with the fraction done, in [0, 1], between all the steps of each
  /// Newton iteration (and of its conjugate gradients, its line search) and
  /// around the reconstructions: at least every few hundredths of a second on
  /// a 100k-triangle part, whose sparse Cholesky factorisations, about a
  /// tenth of a second each, are the longest stretches between calls. It may
  /// throw densecorr::Cancelled to stop (see densecorr/Parallel.h, "Progress
  /// and cancelling").
  std::function<void(double)> progress;
};

/// How a flattening was made.
enum class FlattenMethod
{
  ABF, ///< ABF++ angles, reconstructed by least squares.
  LSCM ///< The fallback: least-squares conformal map of the 3-D angles.
};

/// See FlattenResult::smallestAreaScale.
constexpr double protrusionAreaScale = 1e-8;

/// The result of flattenABF.
struct FlattenResult
{
  /// #V by 2 positions, counter-clockwise, scaled so that the total planar
  /// area equals the 3-D area.
  Points2 uv;
  /// 3 #F angles (corner k of face f at 3f + k) that uv was reconstructed
  /// from: ABF++'s when method is ABF, else the 3-D angles. Pass them to
  /// reconstructFromAngles to flatten again with other pins.
  Eigen::VectorXd angles;
  FlattenMethod method = FlattenMethod::ABF;
  /// Whether ABF++ met the tolerances of ABFOptions.
  bool converged = false;
  /// Newton iterations run.
  int iterations = 0;
  /// Euclidean norm of the gradient of the Lagrangian (angle part and all
  /// constraint residuals) at the last iterate.
  double gradientNorm = 0.0;
  /// Largest constraint residual at the last iterate (see constraintTolerance).
  double constraintError = 0.0;
  /// Mean wall time of one Newton iteration, and of the whole call.
  double secondsPerIteration = 0.0;
  double seconds = 0.0;
  /// The smallest ratio of planar to 3-D triangle area. Below
  /// protrusionAreaScale the part holds a long closed-ended protrusion that
  /// no flattening keeps in double precision, and `note` says where.
  double smallestAreaScale = 1.0;
  /// What happened, in words: the convergence, or why it fell back to LSCM.
  std::string note;
};

/// Flattens a topological disk with ABF++ (Sheffer, Levy, Mogilnitsky and
/// Bogomyakov 2005), free boundary.
///
/// Minimises sum (alpha - beta)^2 / beta^2 over the corner angles alpha,
/// where the optimal angles beta are the 3-D angles, scaled at each interior
/// vertex to sum to 2 pi and clamped to the options' range, subject to: each
/// triangle's angles sum to pi; each interior vertex's angles sum to 2 pi;
/// each interior vertex's wheel closes (law of sines, in log form: the sum of
/// log sin of the angles facing its incoming edges equals that of the angles
/// facing its outgoing edges).
///
/// Newton's method on the Lagrangian from alpha = beta. In log form the
/// Hessian is diagonal (floored at a tenth of the energy's to stay positive
/// definite), so ABF++'s reduction to a sparse symmetric positive definite
/// system of two unknowns per interior vertex is exact. That system is
/// factorised by sparse Cholesky (AMD ordering, analysed once); later steps
/// reuse the factorisation as the preconditioner of conjugate gradients and
/// factorise anew only when those do not converge in 10 iterations. Steps
/// keep every angle inside (0, pi) and are halved until they decrease an l1
/// merit function or the gradient norm. The angles are then turned into
/// positions by reconstructFromAngles pinning two far-apart boundary
/// vertices, and scaled to the 3-D area.
///
/// When Newton does not converge within maxIterations (or its reduced system
/// is not positive definite), or the reconstruction of converged angles has
/// a flipped triangle (signed area <= 0), the last angles' reconstruction
/// and flattenLSCM are compared: the one without flips that stretches less
/// (Sander's L2) is kept, LSCM when neither is free of flips. `converged`
/// and `note` say which and why. Nearly degenerate triangles are only
/// counted in the note.
///
/// V: #V by 3; F: #F by 3 counter-clockwise triangles forming one disk.
/// Throws densecorr::Error when the part is not a disk (see diskBoundaryLoop),
/// a position is not finite, or even the LSCM system cannot be factorised.
FlattenResult flattenABF(const Points& V, const Triangles& F, const ABFOptions& options = {});

} // namespace densecorr

#endif
