// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/ShapeModel.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using densecorr::Points;
using densecorr::ProcrustesOptions;
using densecorr::ShapeModel;

/// A displacement field over the vertices of a shape (`#V by 3`).
using WarpField = std::function<Points(const Points&)>;

/// CGAL's sphere: 162 vertices, radius 0.5 about the origin.
Points sphere()
{
  return densecorr::testing::cgalMesh("sphere").points;
}

/// A similarity as the tests pose shapes: a uniformly random rotation, a
/// translation of a few radii, a scale in [0.5, 2] when asked for.
densecorr::SimilarityTransform randomPose(std::mt19937& random, bool withScale)
{
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> shift(-3.0, 3.0);
  std::uniform_real_distribution<double> logScale(std::log(0.5), std::log(2.0));
  densecorr::SimilarityTransform pose;
  Eigen::Quaterniond q(normal(random), normal(random), normal(random), normal(random));
  pose.rotation = q.normalized().toRotationMatrix();
  pose.translation << shift(random), shift(random), shift(random);
  pose.scale = withScale ? std::exp(logScale(random)) : 1.0;
  return pose;
}

/// A stretch along x, shrinking y and z so that the volume (to first order)
/// and the size stay: a shape change no pose or scale can absorb.
Points stretchAlongX(const Points& shape)
{
  return shape * Eigen::Vector3d(1.0, -0.5, -0.5).asDiagonal();
}

/// A radial bump of width 0.2 round the point of the sphere towards (1, 1, 0).
Points bumpNearXY(const Points& shape)
{
  const Eigen::RowVector3d top = 0.5 * Eigen::RowVector3d(1.0, 1.0, 0.0).normalized();
  Points field(shape.rows(), 3);
  for (Eigen::Index v = 0; v < shape.rows(); ++v)
  {
    const double weight = std::exp(-(shape.row(v) - top).squaredNorm() / (2.0 * 0.2 * 0.2));
    field.row(v) = weight * shape.row(v).normalized();
  }
  return field;
}

struct WarpedPopulation
{
  std::vector<Points> shapes;
  /// Per warp, per shape: the warp's amplitude in that shape.
  std::vector<Eigen::VectorXd> amplitudes;
};

/// `count` shapes, each the sphere plus a random amplitude (uniform in
/// [-0.1, 0.1]) of each warp and a little noise (0.4% of the radius, so that
/// the warps are not the only variation), then randomly posed.
WarpedPopulation warpedPopulation(
  const std::vector<WarpField>& warps, int count, bool withScale, unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> amplitude(-0.1, 0.1);
  std::normal_distribution<double> noise(0.0, 0.002);
  const Points base = sphere();
  WarpedPopulation population;
  population.amplitudes.assign(warps.size(), Eigen::VectorXd(count));
  for (int i = 0; i < count; ++i)
  {
    Points shape = base;
    for (size_t w = 0; w < warps.size(); ++w)
    {
      population.amplitudes[w][i] = amplitude(random);
      shape += population.amplitudes[w][i] * warps[w](base);
    }
    shape = shape.unaryExpr([&](double x) { return x + noise(random); });
    population.shapes.push_back(randomPose(random, withScale).apply(shape));
  }
  return population;
}

Eigen::VectorXd flat(const Points& field)
{
  return Eigen::Map<const Eigen::VectorXd>(field.data(), field.size());
}

/// A displacement field over the sphere carried into the model's frame by
/// the rotation that best maps the sphere onto the model's mean.
Points inModelFrame(const Points& field, const Points& mean)
{
  const Points centredBase = sphere().rowwise() - sphere().colwise().mean();
  const Points centredMean = mean.rowwise() - mean.colwise().mean();
  const Eigen::Matrix3d cross = centredBase.transpose() * centredMean;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d rotation = svd.matrixV() * svd.matrixU().transpose();
  return field * rotation.transpose();
}

/// A field less its parts along the directions that the alignment removes
/// at the mean (translations, rotations, and the scale when scaling): what
/// of the field the aligned shapes can still show.
Eigen::VectorXd withoutPoseDirections(const Points& field, const Points& mean, bool withScale)
{
  const Points centredMean = mean.rowwise() - mean.colwise().mean();
  const Eigen::Index rows = field.size();
  Eigen::MatrixXd poseDirections(rows, withScale ? 7 : 6);
  for (int axis = 0; axis < 3; ++axis)
  {
    Points translation = Points::Zero(mean.rows(), 3);
    translation.col(axis).setOnes();
    poseDirections.col(axis) = flat(translation);
    Points turn(mean.rows(), 3);
    for (Eigen::Index v = 0; v < mean.rows(); ++v)
    {
      turn.row(v) = Eigen::Vector3d::Unit(axis).cross(Eigen::Vector3d(centredMean.row(v)));
    }
    poseDirections.col(3 + axis) = flat(turn);
  }
  if (withScale)
  {
    poseDirections.col(6) = flat(centredMean);
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(poseDirections);
  const Eigen::MatrixXd basis =
    qr.householderQ() * Eigen::MatrixXd::Identity(rows, poseDirections.cols());
  return flat(field) - basis * (basis.transpose() * flat(field));
}

/// The warp's field as the model should find it.
Eigen::VectorXd expectedMode(const WarpField& warp, const Points& mean, bool withScale)
{
  return withoutPoseDirections(inModelFrame(warp(sphere()), mean), mean, withScale);
}

/// A figure for the test's record, in full precision.
std::string figure(double value)
{
  std::ostringstream text;
  text << std::setprecision(9) << value;
  return text.str();
}

double absoluteCosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  return std::abs(a.dot(b)) / (a.norm() * b.norm());
}

double correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  const Eigen::VectorXd ca = a.array() - a.mean();
  const Eigen::VectorXd cb = b.array() - b.mean();
  return ca.dot(cb) / (ca.norm() * cb.norm());
}

double largestDeviation(const std::vector<Points>& shapes)
{
  double largest = 0.0;
  for (const Points& shape : shapes)
  {
    largest = std::max(largest, (shape - shapes.front()).cwiseAbs().maxCoeff());
  }
  return largest;
}

std::vector<Points> posedCopies(int count, bool withScale, unsigned seed)
{
  std::mt19937 random(seed);
  std::vector<Points> copies;
  for (int i = 0; i < count; ++i)
  {
    copies.push_back(randomPose(random, withScale).apply(sphere()));
  }
  return copies;
}

ProcrustesOptions scaling(bool allowScaling)
{
  ProcrustesOptions options;
  options.allowScaling = allowScaling;
  return options;
}

TEST(ShapeModel, RigidCopiesAlignToZeroVariance)
{
  const std::vector<Points> copies = posedCopies(8, false, 1u);
  const auto alignment = densecorr::alignProcrustes(copies);
  EXPECT_TRUE(alignment.converged);
  EXPECT_LE(alignment.iterations, 3);
  EXPECT_LT(largestDeviation(alignment.aligned), 1e-9);
  for (size_t i = 0; i < copies.size(); ++i)
  {
    EXPECT_LT((alignment.transforms[i].apply(copies[i]) - alignment.aligned[i]).norm(), 1e-9);
    EXPECT_NEAR(alignment.transforms[i].rotation.determinant(), 1.0, 1e-12);
    EXPECT_EQ(alignment.transforms[i].scale, 1.0);
  }
  // Without scaling the shapes keep their size: the mean is the sphere's.
  const Points centredSphere = sphere().rowwise() - sphere().colwise().mean();
  EXPECT_NEAR(alignment.mean.norm(), centredSphere.norm(), 1e-9);
  const ShapeModel model = densecorr::buildShapeModel(alignment.aligned);
  EXPECT_EQ(model.modeCount(), 0);
  EXPECT_EQ(model.shapeCount(), 8);
  EXPECT_LT(model.totalVariance, 1e-18);
  RecordProperty("iterations", alignment.iterations);
}

TEST(ShapeModel, SimilarCopiesAlignToZeroVarianceOnlyWithScaling)
{
  const std::vector<Points> copies = posedCopies(8, true, 2u);
  const auto scaled = densecorr::alignProcrustes(copies, scaling(true));
  EXPECT_TRUE(scaled.converged);
  EXPECT_LT(largestDeviation(scaled.aligned), 1e-9);
  for (size_t i = 0; i < copies.size(); ++i)
  {
    EXPECT_LT((scaled.transforms[i].apply(copies[i]) - scaled.aligned[i]).norm(), 1e-9);
  }
  // The model keeps the input's units: the mean's size is the copies' mean size.
  double meanInputSize = 0.0;
  for (const Points& copy : copies)
  {
    meanInputSize += (copy.rowwise() - copy.colwise().mean()).norm() / copies.size();
  }
  EXPECT_NEAR(scaled.mean.norm(), meanInputSize, 1e-9 * meanInputSize);
  EXPECT_EQ(densecorr::buildShapeModel(scaled.aligned).modeCount(), 0);
  // Rotation alone cannot undo the scales: that variance is the model's.
  const auto rigid = densecorr::alignProcrustes(copies);
  EXPECT_GT(largestDeviation(rigid.aligned), 0.1);
  EXPECT_EQ(densecorr::buildShapeModel(rigid.aligned).modeCount(), 1);
  RecordProperty("iterations", scaled.iterations);
}

TEST(ShapeModel, AMirroredCopyIsNotReflectedOntoTheOriginal)
{
  // A mirror image of an asymmetric shape: the best orthogonal map is the
  // reflection, which Procrustes must not use.
  Points original = sphere() + 0.1 * bumpNearXY(sphere());
  original.col(2) += 0.2 * original.col(0).cwiseAbs2();
  Points mirrored = original;
  mirrored.col(0) *= -1.0;
  const auto alignment = densecorr::alignProcrustes({original, mirrored});
  for (const auto& transform : alignment.transforms)
  {
    EXPECT_NEAR(transform.rotation.determinant(), 1.0, 1e-12);
  }
  EXPECT_GT(largestDeviation(alignment.aligned), 0.05);
}

class WarpRecovery : public ::testing::TestWithParam<bool>
{
};

TEST_P(WarpRecovery, OneWarpIsTheFirstModeAndItsAmplitudesTheScores)
{
  const bool withScale = GetParam();
  for (const auto& [name, warp] : {std::pair<std::string, WarpField>{"stretch", stretchAlongX},
         std::pair<std::string, WarpField>{"bump", bumpNearXY}})
  {
    const WarpedPopulation population = warpedPopulation({warp}, 12, withScale, 3u);
    const auto alignment = densecorr::alignProcrustes(population.shapes, scaling(withScale));
    EXPECT_TRUE(alignment.converged) << name;
    const ShapeModel model = densecorr::buildShapeModel(alignment.aligned);
    ASSERT_GE(model.modeCount(), 1) << name;
    const Eigen::VectorXd field = expectedMode(warp, model.mean, withScale);
    const double cosine = absoluteCosine(model.modes.col(0), field);
    const double r = correlation(model.scores.col(0), population.amplitudes[0]);
    // The field merely centred differs from it where the alignment absorbs
    // part of the warp: the bump's radial push, partly a scaling, when scaled.
    const Points carried = inModelFrame(warp(sphere()), model.mean);
    const Points centredField = carried.rowwise() - carried.colwise().mean();
    const double centredCosine = absoluteCosine(model.modes.col(0), flat(centredField));
    EXPECT_GT(cosine, 0.95) << name;
    if (!withScale)
    {
      EXPECT_GT(centredCosine, 0.95) << name;
    }
    EXPECT_GT(std::abs(r), 0.95) << name;
    // The noise spreads over all modes; the warp stands out of it.
    EXPECT_GT(model.explainedFractions[0], 0.85) << name;
    EXPECT_GT(model.variances[0], 10.0 * model.variances[1]) << name;
    RecordProperty(name + "_cosine", figure(cosine));
    RecordProperty(name + "_centred_cosine", figure(centredCosine));
    RecordProperty(name + "_correlation", figure(r));
    RecordProperty(name + "_fraction", figure(model.explainedFractions[0]));
    RecordProperty(name + "_variance_ratio", figure(model.variances[0] / model.variances[1]));
    RecordProperty(name + "_iterations", alignment.iterations);
  }
}

TEST_P(WarpRecovery, TwoWarpsGiveTwoModesSpanningThem)
{
  const bool withScale = GetParam();
  const std::vector<WarpField> warps{stretchAlongX, bumpNearXY};
  const WarpedPopulation population = warpedPopulation(warps, 15, withScale, 4u);
  const auto alignment = densecorr::alignProcrustes(population.shapes, scaling(withScale));
  EXPECT_TRUE(alignment.converged);
  const ShapeModel model = densecorr::buildShapeModel(alignment.aligned);
  ASSERT_GE(model.modeCount(), 2);
  EXPECT_GT(model.explainedFractions.head(2).sum(), 0.95);
  EXPECT_GT(model.variances[1], 10.0 * model.variances[2]);
  RecordProperty("two_mode_fraction", figure(model.explainedFractions.head(2).sum()));
  const Eigen::MatrixXd firstTwo = model.modes.leftCols(2);
  for (size_t w = 0; w < warps.size(); ++w)
  {
    const Eigen::VectorXd field = expectedMode(warps[w], model.mean, withScale);
    // The cosine of the field's angle to the plane of the first two modes.
    const double inPlane = (firstTwo.transpose() * field).norm() / field.norm();
    EXPECT_GT(inPlane, 0.95) << "warp " << w;
    RecordProperty("warp" + std::to_string(w) + "_in_plane", figure(inPlane));
  }
}

INSTANTIATE_TEST_SUITE_P(ShapeModel, WarpRecovery, ::testing::Values(false, true),
  [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "Scaled" : "Rigid"; });

/// Shapes differing in every direction (random vertex noise): n shapes give
/// n - 1 modes, none negligible.
std::vector<Points> noisyShapes(int count, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<Points> shapes;
  for (int i = 0; i < count; ++i)
  {
    Points shape = sphere();
    for (Eigen::Index k = 0; k < shape.size(); ++k)
    {
      shape.data()[k] += noise(random);
    }
    shapes.push_back(shape);
  }
  return shapes;
}

TEST(ShapeModel, ScoresReproduceTheAlignedShapesWithAllModes)
{
  const auto alignment = densecorr::alignProcrustes(noisyShapes(7, 5u), scaling(true));
  const ShapeModel model = densecorr::buildShapeModel(alignment.aligned);
  ASSERT_EQ(model.modeCount(), 6);
  for (int i = 0; i < 7; ++i)
  {
    const Points shape = densecorr::shapeFromScores(model, model.scores.row(i).transpose());
    EXPECT_LT((shape - alignment.aligned[i]).cwiseAbs().maxCoeff(), 1e-9) << "shape " << i;
  }
  const Eigen::MatrixXd gram = model.modes.transpose() * model.modes;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(model.explainedFractions.sum(), 1.0, 1e-9);
  EXPECT_NEAR(model.variances.sum(), model.totalVariance, 1e-12);
  for (int k = 0; k < 6; ++k)
  {
    if (k > 0)
    {
      EXPECT_LE(model.variances[k], model.variances[k - 1]);
    }
    const Eigen::VectorXd scores = model.scores.col(k);
    EXPECT_NEAR(scores.mean(), 0.0, 1e-12);
    EXPECT_NEAR(scores.squaredNorm() / 6.0, model.variances[k], 1e-12);
  }
}

TEST(ShapeModel, ModeCountIsTheRequestedCappedAtOneLessThanTheShapes)
{
  const auto alignment = densecorr::alignProcrustes(noisyShapes(7, 6u));
  densecorr::ShapeModelOptions options;
  options.maximumModes = 2;
  EXPECT_EQ(densecorr::buildShapeModel(alignment.aligned, options).modeCount(), 2);
  options.maximumModes = 100;
  EXPECT_EQ(densecorr::buildShapeModel(alignment.aligned, options).modeCount(), 6);
  options.maximumModes = 0;
  const ShapeModel meanOnly = densecorr::buildShapeModel(alignment.aligned, options);
  EXPECT_EQ(meanOnly.modeCount(), 0);
  EXPECT_EQ(meanOnly.scores.rows(), 7);
}

TEST(ShapeModel, ShapeAlongAModeIsTheMeanPlusStandardDeviations)
{
  const auto alignment =
    densecorr::alignProcrustes(warpedPopulation({stretchAlongX}, 10, false, 7u).shapes);
  const ShapeModel model = densecorr::buildShapeModel(alignment.aligned);
  const Points plusTwo = densecorr::shapeAlongMode(model, 0, 2.0);
  const Points minusTwo = densecorr::shapeAlongMode(model, 0, -2.0);
  EXPECT_LT((0.5 * (plusTwo + minusTwo) - model.mean).norm(), 1e-12);
  const double scoreOfPlusTwo = flat(plusTwo - model.mean).dot(model.modes.col(0));
  EXPECT_NEAR(scoreOfPlusTwo, 2.0 * std::sqrt(model.variances[0]), 1e-12);
  EXPECT_LT((densecorr::shapeAlongMode(model, 0, 0.0) - model.mean).norm(), 1e-15);
}

TEST(ShapeModel, TooFewRoundsAreReportedAsNotConverged)
{
  const WarpedPopulation population = warpedPopulation({bumpNearXY}, 10, true, 8u);
  ProcrustesOptions options = scaling(true);
  options.maximumIterations = 1;
  const auto alignment = densecorr::alignProcrustes(population.shapes, options);
  EXPECT_EQ(alignment.iterations, 1);
  EXPECT_FALSE(alignment.converged);
  EXPECT_GT(alignment.lastMeanChange, options.tolerance);
}

template <typename Call>
std::string errorOf(const Call& call)
{
  try
  {
    call();
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "no error";
}

TEST(ShapeModel, BadInputsAreRejectedWithTheirReason)
{
  using densecorr::alignProcrustes;
  using densecorr::buildShapeModel;
  EXPECT_EQ(errorOf([] { alignProcrustes({sphere()}); }),
    "Procrustes alignment: 1 shape(s) given, at least 2 are needed");
  EXPECT_EQ(
    errorOf([] { buildShapeModel({}); }), "shape model: 0 shape(s) given, at least 2 are needed");
  EXPECT_EQ(errorOf(
              [] {
                alignProcrustes({sphere(), sphere().topRows(100)});
              }),
    "Procrustes alignment: shape 1 has 100 vertices but shape 0 has 162: the shapes must share "
    "one connectivity");
  EXPECT_EQ(errorOf(
              [] {
                alignProcrustes({sphere(), Points(0, 3)});
              }),
    "Procrustes alignment: shape 1 has no vertices");
  Points broken = sphere();
  broken(17, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(errorOf(
              [&] {
                buildShapeModel({sphere(), sphere(), broken});
              }),
    "shape model: shape 2, vertex 17 has a non-finite coordinate");
  broken(17, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(errorOf(
              [&] {
                alignProcrustes({broken, sphere()});
              }),
    "Procrustes alignment: shape 0, vertex 17 has a non-finite coordinate");
  const Points collapsed = Points::Ones(162, 3);
  EXPECT_EQ(errorOf(
              [&] {
                alignProcrustes({sphere(), collapsed});
              }),
    "Procrustes alignment: shape 1 has all its vertices at one point (zero centroid size)");
  const ShapeModel model = buildShapeModel(noisyShapes(3, 9u));
  EXPECT_EQ(errorOf([&] { densecorr::shapeAlongMode(model, 2, 1.0); }),
    "shape model: mode 2 asked for, the model has 2 modes");
  EXPECT_EQ(errorOf([&] { densecorr::shapeAlongMode(model, 0, std::nan("")); }),
    "shape model: the standard deviations along a mode must be finite");
  EXPECT_EQ(errorOf([&] { densecorr::shapeFromScores(model, Eigen::VectorXd::Ones(3)); }),
    "shape model: 3 scores given, the model has 2 modes");
}

} // namespace
