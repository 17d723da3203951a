// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ABF.h"

#include "FaceBlockMatrix.h"
#include "FreeBoundary.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Distortion.h"
#include "densecorr/Geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
/// Fraction of the distance to 0 or pi that one step may cover.
constexpr double stepToBoundary = 0.9;
/// Halvings of a step that does not decrease the residual enough.
constexpr int maxHalvings = 12;
/// Conjugate gradients preconditioned by an earlier factorisation must reach
/// this relative residual within this many iterations, else the reduced
/// system is factorised anew. Newton's outer iteration corrects an inexact
/// step, so 1e-8 suffices: on the 100k-vertex map benchmark it needs one
/// factorisation per part instead of two, and the same 4 iterations.
constexpr double reuseTolerance = 1e-8;
constexpr int reuseIterations = 10;
/// Conjugate gradients give up as soon as the reduction of their last two
/// iterations, kept up, would leave the residual above this many times the
/// tolerance at the last iteration: on a 1M-triangle part the ones that end
/// in a new factorisation stall near 1e-4 from their third iteration on,
/// while the ones that converge gain a factor of 10 or more per iteration.
constexpr double hopelessFactor = 10.0;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// ABFOptions::progress with the fraction done so far: tick() reports it
/// again between the steps of one stage, so that a cancel is seen promptly.
class Progress
{
public:
  explicit Progress(const std::function<void(double)>& callback)
    : callback_(callback)
  {
  }
  void set(double fraction)
  {
    fraction_ = std::max(fraction_, std::min(fraction, 1.0));
    tick();
  }
  void tick() const
  {
    if (callback_)
    {
      callback_(fraction_);
    }
  }

private:
  const std::function<void(double)>& callback_;
  double fraction_ = 0.0;
};

/// The 3-D angles, scaled to 2 pi around interior vertices, then clamped.
Eigen::VectorXd optimalAngles(const Eigen::VectorXd& angles3d, const Triangles& F,
  const std::vector<int>& interiorOfVertex, const ABFOptions& options)
{
  std::vector<double> sum(interiorOfVertex.size(), 0.0);
  for (Eigen::Index c = 0; c < angles3d.size(); ++c)
  {
    sum[F(c / 3, c % 3)] += angles3d[c];
  }
  Eigen::VectorXd beta(angles3d.size());
  for (Eigen::Index c = 0; c < angles3d.size(); ++c)
  {
    const int v = F(c / 3, c % 3);
    const double scale = interiorOfVertex[v] >= 0 && sum[v] > 0.0 ? 2.0 * pi / sum[v] : 1.0;
    beta[c] = std::clamp(scale * angles3d[c], options.minimumAngle, options.maximumAngle);
  }
  return beta;
}

struct Residual
{
  double gradientNorm = 0.0;
  /// The largest constraint residual and the largest angle change asked for
  /// (see ABFOptions), and how many of each miss their tolerance.
  double constraintError = 0.0;
  double stationarity = 0.0;
  Eigen::Index constraintsMissing = 0;
  Eigen::Index anglesMissing = 0;
  Eigen::Index constraintCount = 0;
  Eigen::Index angleCount = 0;
  /// Sum of the absolute constraint residuals, for the merit function.
  double constraintSum = 0.0;

  /// Whether ABFOptions's tolerances are met, but for a few stray corners.
  bool converged(const ABFOptions& options) const
  {
    if (constraintError <= options.constraintTolerance &&
      stationarity <= options.stationarityTolerance)
    {
      return true;
    }
    const auto few = [&](Eigen::Index missing, Eigen::Index count)
    { return static_cast<double>(missing) <= options.strayShare * static_cast<double>(count); };
    return few(constraintsMissing, constraintCount) && few(anglesMissing, angleCount) &&
      constraintError <= options.strayConstraintTolerance &&
      stationarity <= options.strayStationarityTolerance;
  }
};

/// Whether conjugate gradients whose residual norms so far are `norms`
/// cannot reach `target` by iteration maxIterations at their recent rate.
bool hopeless(const std::vector<double>& norms, double target, int maxIterations)
{
  const int k = static_cast<int>(norms.size()) - 1;
  if (k < 2)
  {
    return false;
  }
  const double rate = std::sqrt(norms[k] / norms[k - 2]);
  return norms[k] * std::pow(rate, maxIterations - k) > hopelessFactor * target;
}

/// Conjugate gradients on A x = b, A symmetric positive definite given by
/// its lower triangle, preconditioned by the factorisation of a nearby matrix.
/// Returns whether |A x - b| <= tolerance |b| within maxIterations, false as
/// soon as that is hopeless; x holds the last iterate either way.
template <typename Factorization>
bool preconditionedCG(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
  const Factorization& preconditioner, double tolerance, int maxIterations, Eigen::VectorXd& x,
  const Progress& progress)
{
  const double target = tolerance * b.norm();
  x = preconditioner.solve(b);
  Eigen::VectorXd r = b - A.selfadjointView<Eigen::Lower>() * x;
  Eigen::VectorXd z = preconditioner.solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  std::vector<double> norms;
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    norms.push_back(r.norm());
    if (norms.back() <= target)
    {
      return true;
    }
    if (hopeless(norms, target, maxIterations))
    {
      return false;
    }
    progress.tick();
    const Eigen::VectorXd Ap = A.selfadjointView<Eigen::Lower>() * p;
    const double step = rz / p.dot(Ap);
    x += step * p;
    r -= step * Ap;
    z = preconditioner.solve(r);
    const double rzNext = r.dot(z);
    p = z + (rzNext / rz) * p;
    rz = rzNext;
  }
  return r.norm() <= target;
}

/// Newton's method of ABF++ on the angles of one disk. Unknowns: the angles
/// alpha, one multiplier per triangle (angle sum) and two per interior vertex
/// (planarity at 2c, wheel at 2c + 1). In log form each wheel term depends on
/// one angle, so the Hessian of the Lagrangian is diagonal, and ABF++'s
/// elimination of the angles and then of the triangle multipliers, face by
/// face, is exact; it leaves a symmetric positive definite system in the
/// vertex multipliers whose pattern never changes. Its factorisation is kept
/// and reused as the preconditioner of conjugate gradients while they
/// converge fast, since the system changes little from one step to the next.
class ABFNewton
{
public:
  ABFNewton(const Triangles& F, Eigen::VectorXd beta, const std::vector<int>& interiorOfVertex,
    int interiorCount, const std::vector<int>& vertexOrder, const ABFOptions& options,
    const Progress& progress)
    : options_(options)
    , progress_(progress)
    , schur_(F, interiorOfVertex, interiorCount)
    , beta_(std::move(beta))
    , alpha_(beta_)
    , energyCurvature_(2.0 / beta_.array().square())
    , inverseHessian_(energyCurvature_.cwiseInverse())
    , cotangent_(beta_.size())
    , lambdaTriangle_(Eigen::VectorXd::Zero(F.rows()))
    , lambdaVertex_(Eigen::VectorXd::Zero(2 * interiorCount))
    , faceCount_(static_cast<int>(F.rows()))
    , blockOrder_(detail::unknownOrdering(vertexOrder, interiorOfVertex))
  {
  }

  const Eigen::VectorXd& angles() const { return alpha_; }
  int factorizations() const { return factorizations_; }

  /// The residuals at the current state; also updates the cotangents that
  /// the next step linearises the wheel constraints with.
  Residual residual()
  {
    updateCotangents();
    const Eigen::VectorXd vertexResidual = constraintResidual().cwiseAbs();
    double squares = vertexResidual.squaredNorm();
    Residual result;
    result.constraintCount = vertexResidual.size() + faceCount_;
    result.angleCount = 3 * faceCount_;
    if (vertexResidual.size() > 0)
    {
      result.constraintError = vertexResidual.maxCoeff();
      result.constraintSum = vertexResidual.sum();
      result.constraintsMissing = (vertexResidual.array() > options_.constraintTolerance).count();
    }
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Vector3d gradient = energyGradient(f) +
        Eigen::Vector3d::Constant(lambdaTriangle_[f]) +
        jacobian(f).transpose() * gather(lambdaVertex_, f);
      squares += gradient.squaredNorm();
      const Eigen::Vector3d change =
        gradient.cwiseQuotient(energyCurvature_.segment<3>(3 * f)).cwiseAbs();
      result.stationarity = std::max(result.stationarity, change.maxCoeff());
      result.anglesMissing += (change.array() > options_.stationarityTolerance).count();
      const double triangle = std::abs(alpha_.segment<3>(3 * f).sum() - pi);
      squares += triangle * triangle;
      result.constraintError = std::max(result.constraintError, triangle);
      result.constraintSum += triangle;
      result.constraintsMissing += triangle > options_.constraintTolerance;
    }
    result.gradientNorm = std::sqrt(squares);
    return result;
  }

  /// One Newton step from the state that `current` (the last residual())
  /// describes, shortened to keep every angle inside (0, pi), then halved
  /// until it decreases, by Armijo's rule, either the l1 merit function
  /// energy + mu * sum |constraints| (for which the step of a positive
  /// definite Hessian is a descent direction once mu exceeds the multipliers)
  /// or the norm of the gradient of the Lagrangian (which near the solution
  /// accepts the full steps that the merit function may refuse); when no
  /// halving does, the shortest is kept. Returns the residual at the new
  /// state, or nothing when the reduced system is not positive definite.
  std::optional<Residual> step(const Residual& current)
  {
    updateHessian();
    progress_.tick();
    const Eigen::VectorXd rhs = assemble();
    progress_.tick();
    Eigen::VectorXd lambdaVertex = lambdaVertex_;
    if (rhs.size() > 0 && !solve(rhs, lambdaVertex))
    {
      return std::nullopt;
    }
    progress_.tick();
    Eigen::VectorXd lambdaTriangle(faceCount_);
    const Eigen::VectorXd delta = angleStep(lambdaVertex, lambdaTriangle);
    progress_.tick();
    const double largestMultiplier = std::max(lambdaTriangle.cwiseAbs().maxCoeff(),
      lambdaVertex.size() > 0 ? lambdaVertex.cwiseAbs().maxCoeff() : 0.0);
    meritWeight_ = std::max(meritWeight_, 2.0 * largestMultiplier);
    const double merit = energy() + meritWeight_ * current.constraintSum;
    const double slope = energyGradient().dot(delta) - meritWeight_ * current.constraintSum;

    const Eigen::VectorXd alpha = alpha_;
    const Eigen::VectorXd lambdaTriangleOld = lambdaTriangle_;
    const Eigen::VectorXd lambdaVertexOld = lambdaVertex_;
    double fraction = std::min(1.0, stepToBoundary * distanceToBoundary(alpha, delta));
    Residual next;
    for (int halving = 0; halving <= maxHalvings; ++halving, fraction *= 0.5)
    {
      alpha_ = alpha + fraction * delta;
      lambdaTriangle_ = lambdaTriangleOld + fraction * (lambdaTriangle - lambdaTriangleOld);
      lambdaVertex_ = lambdaVertexOld + fraction * (lambdaVertex - lambdaVertexOld);
      next = residual();
      progress_.tick();
      const bool meritDecreases =
        energy() + meritWeight_ * next.constraintSum <= merit + 1e-4 * fraction * slope;
      const bool gradientDecreases =
        next.gradientNorm <= (1.0 - 1e-4 * fraction) * current.gradientNorm;
      if (meritDecreases || gradientDecreases)
      {
        break;
      }
    }
    return next;
  }

private:
  void updateCotangents() { cotangent_ = alpha_.array().tan().inverse(); }

  /// Diagonal of the Hessian of the Lagrangian: the energy's 2 / beta^2 plus
  /// the wheel multipliers times the second derivative -1 / sin^2 of each log
  /// sine, kept from falling below a tenth of the energy's so that the reduced
  /// system stays positive definite (where the floor holds, convergence is
  /// linear instead of quadratic).
  void updateHessian()
  {
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Matrix<double, 6, 1> lambda = gather(lambdaVertex_, f);
      for (int k = 0; k < 3; ++k)
      {
        const int c = 3 * f + k;
        // Corner k enters the wheel of corner k + 2's vertex with sign +1
        // and that of corner k + 1's vertex with sign -1 (see jacobian()).
        const double wheel = lambda[2 * ((k + 1) % 3) + 1] - lambda[2 * ((k + 2) % 3) + 1];
        const double sine = std::sin(alpha_[c]);
        const double curvature = energyCurvature_[c] + wheel / (sine * sine);
        inverseHessian_[c] = 1.0 / std::max(curvature, 0.1 * energyCurvature_[c]);
      }
    }
  }

  double energy() const
  {
    return 0.5 * (energyCurvature_.array() * (alpha_ - beta_).array().square()).sum();
  }

  Eigen::VectorXd energyGradient() const { return energyCurvature_.cwiseProduct(alpha_ - beta_); }

  Eigen::Vector3d energyGradient(int f) const
  {
    return energyCurvature_.segment<3>(3 * f).cwiseProduct(
      alpha_.segment<3>(3 * f) - beta_.segment<3>(3 * f));
  }

  /// Planarity (2c) and wheel (2c + 1) residuals of the interior vertices.
  Eigen::VectorXd constraintResidual() const
  {
    Eigen::VectorXd residual = Eigen::VectorXd::Zero(lambdaVertex_.size());
    for (Eigen::Index c = 0; c < residual.size() / 2; ++c)
    {
      residual[2 * c] = -2.0 * pi;
    }
    for (int f = 0; f < faceCount_; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int c = schur_.unknown(f, k);
        if (c >= 0)
        {
          residual[2 * c] += alpha_[3 * f + k];
          residual[2 * c + 1] += std::log(std::sin(alpha_[3 * f + (k + 1) % 3])) -
            std::log(std::sin(alpha_[3 * f + (k + 2) % 3]));
        }
      }
    }
    return residual;
  }

  /// Rows of the planarity (2k) and wheel (2k + 1) constraints of corner k's
  /// vertex restricted to face f's three angles; zero for boundary vertices.
  /// The wheel of corner k's vertex is the sum, over its triangles, of log
  /// sin of the angle facing its incoming edge (corner k + 1) minus log sin
  /// of the angle facing its outgoing edge (corner k + 2): by the law of
  /// sines, the log of the ratio of consecutive spoke lengths, which must
  /// add up to zero around the vertex.
  Eigen::Matrix<double, 6, 3> jacobian(int f) const
  {
    Eigen::Matrix<double, 6, 3> J = Eigen::Matrix<double, 6, 3>::Zero();
    for (int k = 0; k < 3; ++k)
    {
      if (schur_.unknown(f, k) < 0)
      {
        continue;
      }
      const int next = (k + 1) % 3;
      const int last = (k + 2) % 3;
      J(2 * k, k) = 1.0;
      J(2 * k + 1, next) = cotangent_[3 * f + next];
      J(2 * k + 1, last) = -cotangent_[3 * f + last];
    }
    return J;
  }

  Eigen::Matrix<double, 6, 1> gather(const Eigen::VectorXd& vertexValues, int f) const
  {
    Eigen::Matrix<double, 6, 1> values = Eigen::Matrix<double, 6, 1>::Zero();
    for (int k = 0; k < 3; ++k)
    {
      const int c = schur_.unknown(f, k);
      if (c >= 0)
      {
        values.segment<2>(2 * k) = vertexValues.segment<2>(2 * c);
      }
    }
    return values;
  }

  /// The reduced matrix into schur_, returning its right-hand side. With
  /// H = diag(1 / d) the Hessian, b1 = -(energy gradient) and b2 = -(triangle
  /// residual), each face contributes J d J^T - j j^T / sum(d) to the matrix
  /// and J d b1 - j (d . b1 - b2) / sum(d) to the right-hand side, where
  /// j = J d 1; the vertex constraint residuals are added once.
  Eigen::VectorXd assemble()
  {
    schur_.setZero();
    Eigen::VectorXd rhs = constraintResidual();
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Vector3d d = inverseHessian_.segment<3>(3 * f);
      const Eigen::Vector3d b1 = -energyGradient(f);
      const double b2 = pi - alpha_.segment<3>(3 * f).sum();
      const Eigen::Matrix<double, 6, 3> J = jacobian(f);
      const Eigen::Matrix<double, 6, 3> Jd = J * d.asDiagonal();
      const Eigen::Matrix<double, 6, 1> j = Jd.rowwise().sum();
      const double dSum = d.sum();
      schur_.add(f, Jd * J.transpose() - (j * j.transpose()) / dSum);
      const Eigen::Matrix<double, 6, 1> faceRhs = Jd * b1 - j * ((d.dot(b1) - b2) / dSum);
      for (int k = 0; k < 3; ++k)
      {
        const int c = schur_.unknown(f, k);
        if (c >= 0)
        {
          rhs.segment<2>(2 * c) += faceRhs.segment<2>(2 * k);
        }
      }
    }
    return rhs;
  }

  /// Solves the reduced system: conjugate gradients preconditioned by the
  /// last factorisation while they converge fast, else a new factorisation.
  bool solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& solution)
  {
    if (factorizations_ > 0 &&
      preconditionedCG(
        schur_.matrix(), rhs, solver_, reuseTolerance, reuseIterations, solution, progress_))
    {
      return true;
    }
    if (factorizations_ == 0)
    {
      solver_.analyzePattern(schur_.matrix(), blockOrder_);
    }
    progress_.tick();
    solver_.factorize(schur_.matrix());
    ++factorizations_;
    if (solver_.info() != Eigen::Success)
    {
      return false;
    }
    solution = solver_.solve(rhs);
    return solution.allFinite();
  }

  /// The angle step, and the triangle multipliers, from the vertex multipliers.
  Eigen::VectorXd angleStep(
    const Eigen::VectorXd& lambdaVertex, Eigen::VectorXd& lambdaTriangle) const
  {
    Eigen::VectorXd delta(alpha_.size());
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Vector3d d = inverseHessian_.segment<3>(3 * f);
      const Eigen::Vector3d b1 = -energyGradient(f);
      const double b2 = pi - alpha_.segment<3>(3 * f).sum();
      const Eigen::Matrix<double, 6, 3> J = jacobian(f);
      const Eigen::Matrix<double, 6, 1> lambda = gather(lambdaVertex, f);
      const Eigen::Matrix<double, 6, 1> j = (J * d.asDiagonal()).rowwise().sum();
      lambdaTriangle[f] = (d.dot(b1) - b2 - j.dot(lambda)) / d.sum();
      delta.segment<3>(3 * f) =
        d.cwiseProduct(b1 - Eigen::Vector3d::Constant(lambdaTriangle[f]) - J.transpose() * lambda);
    }
    return delta;
  }

  /// The largest t for which alpha + t delta stays inside [0, pi].
  static double distanceToBoundary(const Eigen::VectorXd& alpha, const Eigen::VectorXd& delta)
  {
    double t = std::numeric_limits<double>::infinity();
    for (Eigen::Index c = 0; c < alpha.size(); ++c)
    {
      if (delta[c] < 0.0)
      {
        t = std::min(t, alpha[c] / -delta[c]);
      }
      else if (delta[c] > 0.0)
      {
        t = std::min(t, (pi - alpha[c]) / delta[c]);
      }
    }
    return t;
  }

  const ABFOptions& options_;
  const Progress& progress_;
  detail::FaceBlockMatrix schur_;
  detail::SparseCholesky solver_;
  int factorizations_ = 0;
  double meritWeight_ = 0.0;
  Eigen::VectorXd beta_;
  Eigen::VectorXd alpha_;
  Eigen::VectorXd energyCurvature_;
  Eigen::VectorXd inverseHessian_;
  Eigen::VectorXd cotangent_;
  Eigen::VectorXd lambdaTriangle_;
  Eigen::VectorXd lambdaVertex_;
  int faceCount_;
  std::vector<int> blockOrder_;
};

/// What makes a flattening unusable (flipped: signed area <= 0, or not
/// finite), and what is only worth a word (nearly degenerate: area at most
/// 1e-12 of the mean, which the area normalisation makes the 3-D mean).
struct Quality
{
  int flipped = 0;
  int nearlyDegenerate = 0;
  bool finite = true;
  /// The smallest ratio of planar to 3-D triangle area, and where it is.
  double smallestScale = 1.0;
  Eigen::Vector3d smallestScaleAt = Eigen::Vector3d::Zero();

  bool usable() const { return finite && flipped == 0; }
  std::string describe() const
  {
    std::ostringstream text;
    if (!finite)
    {
      text << "non-finite positions";
      return text.str();
    }
    text << flipped << " flipped and " << nearlyDegenerate << " nearly degenerate triangles";
    return text.str();
  }

  /// Where the flattening shrinks a part beyond use, which a long tube does:
  /// any angle-preserving flattening shrinks it exponentially along its
  /// length, and what folds such flattenings is nearly always one. Empty
  /// otherwise.
  std::string protrusionHint() const
  {
    if (!finite || smallestScale >= protrusionAreaScale)
    {
      return {};
    }
    std::ostringstream text;
    text << "; its area scale falls to " << smallestScale << " near ("
         << smallestScaleAt.transpose()
         << "): the part holds a long closed-ended protrusion there, such as a tail, a horn or "
            "a finger, which no flattening keeps in double precision; give its tip a "
            "landmark on both meshes, which an automatic slit then opens, or put the tip on a path";
    return text.str();
  }
};

Quality checkFlattening(const Points& V, const Triangles& F, const Points2& uv)
{
  Quality quality;
  quality.finite = uv.allFinite();
  if (!quality.finite)
  {
    return quality;
  }
  const double tiny = 1e-12 * surfaceArea(V, F) / static_cast<double>(F.rows());
  for (int f = 0; f < static_cast<int>(F.rows()); ++f)
  {
    const double area = signedArea(F, uv, f);
    const bool flipped = isFlipped(F, uv, f);
    quality.flipped += flipped;
    quality.nearlyDegenerate += !flipped && area <= tiny;
    const Eigen::Vector3d a = V.row(F(f, 0));
    const Eigen::Vector3d b = V.row(F(f, 1));
    const Eigen::Vector3d c = V.row(F(f, 2));
    const double area3d = 0.5 * (b - a).cross(c - a).norm();
    if (area3d > tiny && std::abs(area) / area3d < quality.smallestScale)
    {
      quality.smallestScale = std::abs(area) / area3d;
      quality.smallestScaleAt = (a + b + c) / 3.0;
    }
  }
  return quality;
}

/// A flattening reconstructed from some angles, and how good it is.
struct Reconstruction
{
  Points2 uv;
  Quality quality;
  std::string failure;

  bool usable() const { return failure.empty() && quality.usable(); }
  /// "has ..." or "failed: ...", to follow "its reconstruction".
  std::string describe() const
  {
    return failure.empty() ? "has " + quality.describe() : "failed: " + failure;
  }
};

Reconstruction reconstruct(const Points& V, const Triangles& F, const Indices& boundary,
  const Eigen::VectorXd& angles, const std::vector<int>& vertexOrder)
{
  Reconstruction result;
  try
  {
    result.uv = detail::flattenFreeBoundary(V, F, angles, boundary, vertexOrder);
  }
  catch (const Error& error)
  {
    result.failure = error.what();
    return result;
  }
  result.quality = checkFlattening(V, F, result.uv);
  return result;
}

/// What Newton's method of ABF++ reached.
struct NewtonOutcome
{
  Eigen::VectorXd angles;
  /// False when the reduced system was not positive definite.
  bool solved = true;
  std::string state;
};

/// The share of flattenABF's progress that Newton's k-th iteration ends at:
/// it usually converges in 4 to 6.
double newtonProgress(int k)
{
  return 0.8 * (1.0 - std::pow(0.6, k));
}

NewtonOutcome runNewton(const Points& V, const Triangles& F, const Indices& boundary,
  const Eigen::VectorXd& angles3d, const std::vector<int>& vertexOrder, const ABFOptions& options,
  FlattenResult& result, Progress& progress)
{
  std::vector<int> interiorOfVertex(V.rows(), 0);
  for (Eigen::Index i = 0; i < boundary.size(); ++i)
  {
    interiorOfVertex[boundary[i]] = -1;
  }
  int interiorCount = 0;
  for (int& interior : interiorOfVertex)
  {
    if (interior == 0)
    {
      interior = interiorCount++;
    }
  }
  ABFNewton newton(F, optimalAngles(angles3d, F, interiorOfVertex, options), interiorOfVertex,
    interiorCount, vertexOrder, options, progress);
  progress.tick();

  const auto start = Clock::now();
  Residual residual = newton.residual();
  const auto converged = [&] { return residual.converged(options); };
  NewtonOutcome outcome;
  while (outcome.solved && !converged() && result.iterations < options.maxIterations)
  {
    const std::optional<Residual> next = newton.step(residual);
    ++result.iterations;
    progress.set(newtonProgress(result.iterations));
    outcome.solved = next.has_value();
    if (outcome.solved)
    {
      residual = *next;
    }
  }
  result.converged = outcome.solved && converged();
  result.gradientNorm = residual.gradientNorm;
  result.constraintError = residual.constraintError;
  result.secondsPerIteration =
    result.iterations > 0 ? secondsSince(start) / result.iterations : 0.0;
  outcome.angles = newton.angles();

  std::ostringstream state;
  state << "largest constraint residual " << residual.constraintError << " ("
        << residual.constraintsMissing << " above " << options.constraintTolerance
        << "), stationarity " << residual.stationarity << " (" << residual.anglesMissing
        << " angles above " << options.stationarityTolerance << "), " << newton.factorizations()
        << " factorisations";
  outcome.state = state.str();
  return outcome;
}

/// How Newton's method ended, in words.
std::string newtonSummary(
  const NewtonOutcome& newton, const FlattenResult& result, const ABFOptions& options)
{
  if (!newton.solved)
  {
    return "ABF++ stopped at iteration " + std::to_string(result.iterations) +
      ": its reduced system is not positive definite (or gave non-finite multipliers)";
  }
  if (!result.converged)
  {
    return "ABF++ did not converge in " + std::to_string(options.maxIterations) + " iterations (" +
      newton.state + ")";
  }
  return "ABF++ converged in " + std::to_string(result.iterations) + " iterations (" +
    newton.state + ")";
}
} // namespace

FlattenResult flattenABF(const Points& V, const Triangles& F, const ABFOptions& options)
{
  const auto start = Clock::now();
  Progress progress(options.progress);
  progress.set(0.0);
  const Indices boundary = diskBoundaryLoop(F, static_cast<int>(V.rows()));
  if (!V.allFinite())
  {
    throw Error("flattenABF: a vertex position is not finite");
  }
  const Eigen::VectorXd angles3d = cornerAngles(V, F);
  const std::vector<int> vertexOrder = detail::vertexOrdering(F, static_cast<int>(V.rows()));
  FlattenResult result;
  const NewtonOutcome newton =
    runNewton(V, F, boundary, angles3d, vertexOrder, options, result, progress);
  const std::string summary = newtonSummary(newton, result, options);
  progress.set(newtonProgress(options.maxIterations));
  Reconstruction abf;
  abf.failure = "ABF++ gave non-finite angles";
  if (newton.angles.allFinite())
  {
    abf = reconstruct(V, F, boundary, newton.angles, vertexOrder);
  }
  progress.set(0.9);
  const auto accept = [&](const Reconstruction& chosen, FlattenMethod method,
                        const Eigen::VectorXd& angles, const std::string& note)
  {
    result.uv = chosen.uv;
    result.method = method;
    result.angles = angles;
    result.note = note + chosen.quality.protrusionHint();
    result.smallestAreaScale = chosen.quality.smallestScale;
    result.seconds = secondsSince(start);
    progress.set(1.0);
    return result;
  };
  if (result.converged && abf.usable())
  {
    return accept(
      abf, FlattenMethod::ABF, newton.angles, summary + "; its reconstruction " + abf.describe());
  }
  // Short of convergence the angles can still be nearly consistent (ABF++
  // meets the constraints long before stationarity on parts that hold whole
  // tubes, such as limbs): their reconstruction is then usually far better
  // than LSCM's, so the one of the two that stretches less without folding
  // is kept.
  const Reconstruction lscm = reconstruct(V, F, boundary, angles3d, vertexOrder);
  progress.set(0.97);
  if (!lscm.failure.empty() && !abf.usable())
  {
    throw Error("flattenABF: " + summary + "; its reconstruction " + abf.describe() +
      ", and LSCM's failed too: " + lscm.failure);
  }
  const std::string both = "; its reconstruction " + abf.describe() + ", LSCM's " + lscm.describe();
  // Stretch is measured only here, where the two compete: the filters
  // measure the chosen one anyway.
  const auto stretch = [&](const Reconstruction& r)
  { return measureDistortion(V, F, r.uv).stretchL2; };
  if (abf.usable() && !(lscm.usable() && stretch(lscm) < stretch(abf)))
  {
    return accept(abf, FlattenMethod::ABF, newton.angles,
      summary + both + "; kept ABF++'s, which stretches less");
  }
  return accept(lscm, FlattenMethod::LSCM, angles3d, summary + both + "; fell back to LSCM");
}

} // namespace densecorr
