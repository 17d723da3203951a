// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_ShapeModel_h
#define densecorr_ShapeModel_h

#include "densecorr/Mesh.h"

#include <Eigen/Core>

#include <vector>

/// A statistical shape model of shapes in dense correspondence (the meshes a
/// batch registered to one template's connectivity): generalised Procrustes
/// alignment, then principal component analysis of the aligned shapes. Every
/// shape is a `#V by 3` Points with the same #V, row v of each shape being
/// the same (corresponding) vertex.
namespace densecorr
{

/// A similarity transform of points given as rows:
/// aligned = scale * points * rotation^T + translation.
struct SimilarityTransform
{
  /// A proper rotation (determinant +1, never a reflection).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::RowVector3d translation = Eigen::RowVector3d::Zero();
  /// 1 unless ProcrustesOptions::allowScaling.
  double scale = 1.0;

  /// `#V by 3` points transformed.
  Points apply(const Points& points) const;
};

struct ProcrustesOptions
{
  /// false: each shape is only rotated and translated (its size is part of
  /// its shape, the model's units are the input's); true: also scaled, so
  /// the model describes shape alone. The scaled shapes are brought to the
  /// input shapes' mean centroid size, so that the model keeps their units.
  bool allowScaling = false;
  /// Alignment rounds at most (each aligns every shape to the current mean).
  int maximumIterations = 100;
  /// Converged once the mean, normalised to unit centroid size, moves less
  /// than this between two rounds (its Frobenius norm: a fraction of its size).
  double tolerance = 1e-10;
};

/// Shapes after generalised Procrustes alignment.
struct ProcrustesAlignment
{
  /// The shapes, in their input order, each centred on the origin and
  /// rotated (and scaled) onto the mean; the frame is the first shape's.
  std::vector<Points> aligned;
  /// Per shape: aligned[i] == transforms[i].apply(input shape i).
  std::vector<SimilarityTransform> transforms;
  /// `#V by 3` mean of the aligned shapes.
  Points mean;
  /// Rounds run (at least 1).
  int iterations = 0;
  /// Whether the mean's change fell below the tolerance within the rounds.
  bool converged = false;
  /// The unit-size mean's change in the last round.
  double lastMeanChange = 0.0;
};

/// Generalised Procrustes alignment of shapes sharing connectivity: starting
/// from the first shape, every round aligns each shape to the mean (the
/// optimal rotation by SVD, with the reflection excluded; the translation of
/// the centroids; the least-squares scale when allowed), then recomputes the
/// mean and normalises it to unit centroid size so that it cannot shrink to
/// a point, until it moves less than the tolerance or the rounds run out.
/// `shapes` is taken by value and aligned in place: pass it with std::move
/// to hold the shapes once (a thousand 1M-vertex shapes take 24 GB).
/// Throws densecorr::Error naming the shape (and vertex) for fewer than 2
/// shapes, a shape without vertices, differing vertex counts, a non-finite
/// coordinate, or a shape with all its vertices at one point.
ProcrustesAlignment alignProcrustes(
  std::vector<Points> shapes, const ProcrustesOptions& options = {});

struct ShapeModelOptions
{
  /// Modes kept at most; negative: all. n shapes give at most n - 1 modes.
  int maximumModes = -1;
  /// Modes whose variance is below this fraction of the total are dropped:
  /// the model is computed through the n by n Gram matrix, whose eigenvalues
  /// are only resolved to about n * 1e-16 of the total, so below this a
  /// "mode" would be rounding noise, not a direction of the data.
  double minimumVarianceFraction = 1e-10;
  /// Shapes whose RMS distance to the mean is below this fraction of the
  /// mean's centroid size count as identical: the model has no modes.
  double identicalShapesTolerance = 1e-10;
};

/// A linear model of shape: shape i == mean + sum_k scores(i, k) * mode k.
struct ShapeModel
{
  /// `#V by 3` mean of the shapes.
  Points mean;
  /// 3#V by K modes, column k a unit vector, in decreasing order of variance.
  /// Entry c * #V + v of a column is coordinate c of vertex v (the memory
  /// order of Points): modeDisplacement(k) gives it as `#V by 3`.
  Eigen::MatrixXd modes;
  /// K variances of the scores along the modes (over n - 1), decreasing.
  Eigen::VectorXd variances;
  /// K fractions of the total variance that the modes explain.
  Eigen::VectorXd explainedFractions;
  /// The total variance of the shapes (the sum over all 3#V coordinates).
  double totalVariance = 0.0;
  /// n by K: row i the coordinates of shape i along the modes.
  Eigen::MatrixXd scores;

  int modeCount() const { return static_cast<int>(modes.cols()); }
  int shapeCount() const { return static_cast<int>(scores.rows()); }
  /// `#V by 3` mode k (a unit displacement field over the vertices).
  Points modeDisplacement(int k) const;
};

/// PCA of shapes already aligned (ProcrustesAlignment::aligned), through the
/// n by n Gram matrix of the centred shapes rather than the 3#V by 3#V
/// covariance, so that it costs O(n^2 #V) time and O(n^2 + n #V) memory
/// (the shapes themselves are not copied; the modes take 3#V * K doubles).
/// Throws densecorr::Error for the bad inputs alignProcrustes() rejects
/// (except a shape at one point, which is a valid shape here).
ShapeModel buildShapeModel(
  const std::vector<Points>& alignedShapes, const ShapeModelOptions& options = {});

/// mean + standardDeviations * sqrt(variances[k]) * mode k, as `#V by 3`:
/// the shapes at +-2 standard deviations along a mode. Throws
/// densecorr::Error for a mode out of range or a non-finite deviation.
Points shapeAlongMode(const ShapeModel& model, int k, double standardDeviations);

/// mean + sum_k scores[k] * mode k for the first scores.size() modes, as
/// `#V by 3` (a shape's row of ShapeModel::scores gives it back). Throws
/// densecorr::Error for more scores than modes or a non-finite score.
Points shapeFromScores(const ShapeModel& model, const Eigen::VectorXd& scores);

} // namespace densecorr

#endif
