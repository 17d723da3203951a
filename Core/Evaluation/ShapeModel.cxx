// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ShapeModel.h"

#include "densecorr/Parallel.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <string>
#include <thread>

namespace densecorr
{
namespace
{

/// A shape's coordinates as one vector of 3#V, in Points' memory order (all
/// x, then all y, then all z): the layout of a mode.
Eigen::Map<const Eigen::VectorXd> flattened(const Points& shape)
{
  return {shape.data(), shape.size()};
}

/// Throws densecorr::Error, prefixed by `what`, unless the shapes can be
/// modelled together: at least two, with the same (non-zero) vertex count,
/// every coordinate finite.
void validateShapes(const std::vector<Points>& shapes, const std::string& what)
{
  if (shapes.size() < 2)
  {
    throw Error(
      what + ": " + std::to_string(shapes.size()) + " shape(s) given, at least 2 are needed");
  }
  const Eigen::Index vertices = shapes.front().rows();
  for (size_t i = 0; i < shapes.size(); ++i)
  {
    const Points& shape = shapes[i];
    const std::string name = what + ": shape " + std::to_string(i);
    if (shape.rows() == 0)
    {
      throw Error(name + " has no vertices");
    }
    if (shape.rows() != vertices)
    {
      throw Error(name + " has " + std::to_string(shape.rows()) + " vertices but shape 0 has " +
        std::to_string(vertices) + ": the shapes must share one connectivity");
    }
    if (!shape.allFinite())
    {
      Eigen::Index vertex = 0;
      while (shape.row(vertex).allFinite())
      {
        ++vertex;
      }
      throw Error(name + ", vertex " + std::to_string(vertex) + " has a non-finite coordinate");
    }
  }
}

Points meanOf(const std::vector<Points>& shapes)
{
  Points sum = Points::Zero(shapes.front().rows(), 3);
  for (const Points& shape : shapes)
  {
    sum += shape;
  }
  return sum / static_cast<double>(shapes.size());
}

/// The similarity, about the origin, that best maps the centred `shape` onto
/// the centred `reference` in least squares (Kabsch / Umeyama): the
/// rotation from the SVD of their cross-covariance, its last axis flipped
/// where the best orthogonal map would be a reflection.
SimilarityTransform bestSimilarityAboutOrigin(
  const Points& shape, const Points& reference, bool allowScaling)
{
  const Eigen::Matrix3d crossCovariance = shape.transpose() * reference;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(
    crossCovariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const bool reflection = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0;
  const Eigen::Vector3d axisSigns(1.0, 1.0, reflection ? -1.0 : 1.0);
  SimilarityTransform best;
  best.rotation = svd.matrixV() * axisSigns.asDiagonal() * svd.matrixU().transpose();
  if (allowScaling)
  {
    best.scale = svd.singularValues().dot(axisSigns) / shape.squaredNorm();
  }
  return best;
}

/// `outer` after `inner`, in SimilarityTransform's row convention.
SimilarityTransform composed(const SimilarityTransform& outer, const SimilarityTransform& inner)
{
  SimilarityTransform both;
  both.rotation = outer.rotation * inner.rotation;
  both.scale = outer.scale * inner.scale;
  both.translation =
    outer.scale * inner.translation * outer.rotation.transpose() + outer.translation;
  return both;
}

/// Moves every shape's centroid to the origin (recording it in its
/// transform); returns the shapes' mean centroid size. A shape with all its
/// vertices at one point has no rotation to find: it is rejected.
double centreShapes(std::vector<Points>& shapes, std::vector<SimilarityTransform>& transforms)
{
  double sizeSum = 0.0;
  for (size_t i = 0; i < shapes.size(); ++i)
  {
    const Eigen::RowVector3d centroid = shapes[i].colwise().mean();
    shapes[i].rowwise() -= centroid;
    transforms[i].translation = -centroid;
    const double size = shapes[i].norm();
    if (size == 0.0)
    {
      throw Error("Procrustes alignment: shape " + std::to_string(i) +
        " has all its vertices at one point (zero centroid size)");
    }
    sizeSum += size;
  }
  return sizeSum / static_cast<double>(shapes.size());
}

/// One round: every (centred) shape moved in place onto the reference.
void alignRound(std::vector<Points>& shapes, std::vector<SimilarityTransform>& transforms,
  const Points& reference, bool allowScaling)
{
  parallelFor(static_cast<int>(shapes.size()),
    [&](int i)
    {
      const SimilarityTransform step =
        bestSimilarityAboutOrigin(shapes[i], reference, allowScaling);
      shapes[i] = step.scale * shapes[i] * step.rotation.transpose();
      transforms[i] = composed(step, transforms[i]);
    });
}

/// The scaled shapes end at the unit size of the reference; they are brought
/// back to the input's mean size so that the model is in the input's units.
void restoreUnits(ProcrustesAlignment& alignment, double size)
{
  SimilarityTransform resize;
  resize.scale = size;
  for (size_t i = 0; i < alignment.aligned.size(); ++i)
  {
    alignment.aligned[i] *= size;
    alignment.transforms[i] = composed(resize, alignment.transforms[i]);
  }
  alignment.mean *= size;
}

} // namespace

Points SimilarityTransform::apply(const Points& points) const
{
  Points moved = scale * points * rotation.transpose();
  moved.rowwise() += translation;
  return moved;
}

ProcrustesAlignment alignProcrustes(std::vector<Points> shapes, const ProcrustesOptions& options)
{
  validateShapes(shapes, "Procrustes alignment");
  ProcrustesAlignment alignment;
  alignment.transforms.resize(shapes.size());
  const double meanInputSize = centreShapes(shapes, alignment.transforms);
  Points reference = shapes.front() / shapes.front().norm();
  const int rounds = std::max(options.maximumIterations, 1);
  while (alignment.iterations < rounds && !alignment.converged)
  {
    alignRound(shapes, alignment.transforms, reference, options.allowScaling);
    ++alignment.iterations;
    alignment.mean = meanOf(shapes);
    const double meanSize = alignment.mean.norm();
    if (meanSize == 0.0)
    {
      throw Error("Procrustes alignment: the mean of the aligned shapes collapsed to a point");
    }
    // The mean is renormalised each round: aligned to a shrinking mean, the
    // scaled shapes would shrink with it, towards the trivial fit of size 0.
    Points nextReference = alignment.mean / meanSize;
    alignment.lastMeanChange = (nextReference - reference).norm();
    alignment.converged = alignment.lastMeanChange < options.tolerance;
    reference = std::move(nextReference);
  }
  alignment.aligned = std::move(shapes);
  if (options.allowScaling)
  {
    restoreUnits(alignment, meanInputSize);
  }
  return alignment;
}

namespace
{

/// The centred shapes' coordinates are read in blocks of this many doubles
/// (rows of 3#V times n shapes): large enough for an efficient matrix
/// product, small enough not to copy the shapes.
constexpr Eigen::Index blockDoubles = Eigen::Index(1) << 22;

/// Rows [first, first + count) of the centred data matrix, 3#V by n.
Eigen::MatrixXd centredBlock(
  const std::vector<Points>& shapes, const Points& mean, Eigen::Index first, Eigen::Index count)
{
  Eigen::MatrixXd block(count, static_cast<Eigen::Index>(shapes.size()));
  const auto meanRows = flattened(mean).segment(first, count);
  for (size_t i = 0; i < shapes.size(); ++i)
  {
    block.col(static_cast<Eigen::Index>(i)) = flattened(shapes[i]).segment(first, count) - meanRows;
  }
  return block;
}

/// Runs blockTask(chunk, first, count) over the 3#V coordinate rows in
/// blocks, with one parallel task per contiguous chunk of rows (one per
/// core): a block's task knows its chunk so that it may accumulate into the
/// chunk's own result without locking.
template <typename BlockTask>
void forEachRowBlock(Eigen::Index rows, Eigen::Index shapes, int chunks, const BlockTask& blockTask)
{
  const Eigen::Index blockRows = std::max<Eigen::Index>(256, blockDoubles / shapes);
  const Eigen::Index chunkRows = (rows + chunks - 1) / chunks;
  parallelFor(chunks,
    [&](int chunk)
    {
      const Eigen::Index end = std::min(rows, (chunk + 1) * chunkRows);
      for (Eigen::Index first = chunk * chunkRows; first < end; first += blockRows)
      {
        blockTask(chunk, first, std::min(blockRows, end - first));
      }
    });
}

int chunkCount(Eigen::Index rows)
{
  const Eigen::Index cores = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::clamp<Eigen::Index>(rows / 4096, 1, cores));
}

/// The n by n Gram matrix of the centred shapes (inner products of shape i
/// and shape j minus the mean), without forming the 3#V by n data matrix.
Eigen::MatrixXd centredGram(const std::vector<Points>& shapes, const Points& mean)
{
  const Eigen::Index n = static_cast<Eigen::Index>(shapes.size());
  const Eigen::Index rows = mean.size();
  const int chunks = chunkCount(rows);
  std::vector<Eigen::MatrixXd> chunkGrams(chunks, Eigen::MatrixXd::Zero(n, n));
  forEachRowBlock(rows, n, chunks,
    [&](int chunk, Eigen::Index first, Eigen::Index count)
    {
      const Eigen::MatrixXd block = centredBlock(shapes, mean, first, count);
      chunkGrams[chunk].selfadjointView<Eigen::Lower>().rankUpdate(block.transpose());
    });
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(n, n);
  for (const Eigen::MatrixXd& chunkGram : chunkGrams)
  {
    gram += chunkGram;
  }
  return gram.selfadjointView<Eigen::Lower>();
}

/// How many of the Gram matrix's eigenvalues (decreasing) make modes.
Eigen::Index keptModeCount(
  const Eigen::VectorXd& decreasingEigenvalues, double gramTrace, const ShapeModelOptions& options)
{
  const Eigen::Index n = decreasingEigenvalues.size();
  Eigen::Index kept =
    options.maximumModes < 0 ? n - 1 : std::min<Eigen::Index>(options.maximumModes, n - 1);
  while (kept > 0 && decreasingEigenvalues[kept - 1] <= options.minimumVarianceFraction * gramTrace)
  {
    --kept;
  }
  return kept;
}

/// Flips each mode (with its scores) so that its largest component is
/// positive: the eigensolver's signs are arbitrary, a model's should not be.
void fixModeSigns(ShapeModel& model)
{
  for (Eigen::Index k = 0; k < model.modes.cols(); ++k)
  {
    Eigen::Index largest = 0;
    model.modes.col(k).cwiseAbs().maxCoeff(&largest);
    if (model.modes(largest, k) < 0.0)
    {
      model.modes.col(k) *= -1.0;
      model.scores.col(k) *= -1.0;
    }
  }
}

/// Whether the shapes' RMS distance to their mean is negligible against the
/// mean's size (identical up to rounding after alignment).
bool shapesIdentical(const Points& mean, double gramTrace, Eigen::Index n, double tolerance)
{
  const double meanSize = (mean.rowwise() - mean.colwise().mean()).norm();
  const double rmsDistance = std::sqrt(gramTrace / static_cast<double>(n));
  return rmsDistance <= tolerance * meanSize;
}

} // namespace

Points ShapeModel::modeDisplacement(int k) const
{
  if (k < 0 || k >= modeCount())
  {
    throw Error("shape model: mode " + std::to_string(k) + " asked for, the model has " +
      std::to_string(modeCount()) + " modes");
  }
  return Eigen::Map<const Points>(modes.col(k).data(), mean.rows(), 3);
}

ShapeModel buildShapeModel(
  const std::vector<Points>& alignedShapes, const ShapeModelOptions& options)
{
  validateShapes(alignedShapes, "shape model");
  const Eigen::Index n = static_cast<Eigen::Index>(alignedShapes.size());
  ShapeModel model;
  model.mean = meanOf(alignedShapes);
  const Eigen::MatrixXd gram = centredGram(alignedShapes, model.mean);
  const double gramTrace = gram.trace();
  model.totalVariance = gramTrace / static_cast<double>(n - 1);
  // Identical shapes have no modes: the Gram matrix's eigenvectors would be
  // directions of rounding noise.
  Eigen::VectorXd eigenvalues(0);
  Eigen::MatrixXd eigenvectors(n, 0);
  if (!shapesIdentical(model.mean, gramTrace, n, options.identicalShapesTolerance))
  {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(gram);
    // The solver sorts increasingly; the model's modes go by decreasing variance.
    const Eigen::Index kept = keptModeCount(solver.eigenvalues().reverse(), gramTrace, options);
    eigenvalues = solver.eigenvalues().reverse().head(kept);
    eigenvectors = solver.eigenvectors().rowwise().reverse().leftCols(kept);
  }
  model.variances = eigenvalues / static_cast<double>(n - 1);
  model.explainedFractions = eigenvalues / gramTrace;
  // With X the 3#V by n centred data and X^T X = U diag(s^2) U^T, shape i's
  // score on mode k is u_ik * s_k and mode k is X^T u_k / s_k, read off X
  // block by block.
  const Eigen::VectorXd singularValues = eigenvalues.cwiseSqrt();
  model.scores = eigenvectors * singularValues.asDiagonal();
  const Eigen::MatrixXd modeWeights = eigenvectors * singularValues.cwiseInverse().asDiagonal();
  const Eigen::Index rows = model.mean.size();
  model.modes.resize(rows, eigenvalues.size());
  forEachRowBlock(rows, n, chunkCount(rows),
    [&](int, Eigen::Index first, Eigen::Index count)
    {
      model.modes.middleRows(first, count) =
        centredBlock(alignedShapes, model.mean, first, count) * modeWeights;
    });
  fixModeSigns(model);
  return model;
}

Points shapeAlongMode(const ShapeModel& model, int k, double standardDeviations)
{
  if (!std::isfinite(standardDeviations))
  {
    throw Error("shape model: the standard deviations along a mode must be finite");
  }
  const Points mode = model.modeDisplacement(k); // checks k first
  return model.mean + standardDeviations * std::sqrt(model.variances[k]) * mode;
}

Points shapeFromScores(const ShapeModel& model, const Eigen::VectorXd& scores)
{
  if (scores.size() > model.modeCount())
  {
    throw Error("shape model: " + std::to_string(scores.size()) + " scores given, the model has " +
      std::to_string(model.modeCount()) + " modes");
  }
  if (!scores.allFinite())
  {
    throw Error("shape model: a score is not finite");
  }
  const Eigen::VectorXd shape =
    flattened(model.mean) + model.modes.leftCols(scores.size()) * scores;
  return Eigen::Map<const Points>(shape.data(), model.mean.rows(), 3);
}

} // namespace densecorr
