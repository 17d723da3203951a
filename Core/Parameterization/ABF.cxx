// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ABF.h"

#include "FaceBlockMatrix.h"
#include "FreeBoundary.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/DiskTopology.h"

#include <Eigen/SparseCholesky>
#include <unsupported/Eigen/SparseExtra>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <cstdlib>//DEBUG

namespace densecorr
{

namespace
{
constexpr double pi = 3.14159265358979323846;
/// Fraction of the distance to 0 or pi that one step may cover.
constexpr double stepToBoundary = 0.9;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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
  double constraintError = 0.0;
  double stationarity = 0.0;
};

/// Conjugate gradients on A x = b, A symmetric positive definite given by
/// its lower triangle, preconditioned by the factorisation of a nearby matrix.
/// Returns whether |A x - b| <= tolerance |b| within maxIterations; x holds
/// the last iterate either way.
template <typename Factorization>
bool preconditionedCG(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& b,
  const Factorization& preconditioner, double tolerance, int maxIterations, Eigen::VectorXd& x)
{
  const double target = tolerance * b.norm();
  x = preconditioner.solve(b);
  Eigen::VectorXd r = b - A.selfadjointView<Eigen::Lower>() * x;
  Eigen::VectorXd z = preconditioner.solve(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    if (r.norm() <= target)
    {
      return true;
    }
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
/// one angle, so the Hessian of the Lagrangian is diagonal and exact:
/// ABF++'s elimination of the angles and then the triangle multipliers, face
/// by face, costs no approximation, and leaves a symmetric positive definite
/// system in the vertex multipliers whose pattern never changes. Its
/// factorisation is kept and reused, as the preconditioner of conjugate
/// gradients, while the system changes little from one step to the next.
class ABFNewton
{
public:
  ABFNewton(const Triangles& F, Eigen::VectorXd beta, const std::vector<int>& interiorOfVertex,
    int interiorCount)
    : schur_(F, interiorOfVertex, interiorCount)
    , beta_(std::move(beta))
    , alpha_(beta_)
    , energyCurvature_(2.0 / beta_.array().square())
    , inverseHessian_(energyCurvature_.cwiseInverse())
    , cotangent_(beta_.size())
    , lambdaTriangle_(Eigen::VectorXd::Zero(F.rows()))
    , lambdaVertex_(Eigen::VectorXd::Zero(2 * interiorCount))
    , faceCount_(static_cast<int>(F.rows()))
  {
  }

  const Eigen::VectorXd& angles() const { return alpha_; }
  int factorizations() const { return factorizations_; }

  Residual residual()
  {
    updateCotangents();
    Eigen::VectorXd vertexResidual = constraintResidual();
    double squares = vertexResidual.squaredNorm();
    Residual result;
    if (vertexResidual.size() > 0)
    {
      result.constraintError = vertexResidual.cwiseAbs().maxCoeff();
    }
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Vector3d gradient = energyGradient(f) +
        Eigen::Vector3d::Constant(lambdaTriangle_[f]) +
        jacobian(f).transpose() * gather(lambdaVertex_, f);
      squares += gradient.squaredNorm();
      result.stationarity = std::max(result.stationarity,
        gradient.cwiseQuotient(energyCurvature_.segment<3>(3 * f)).cwiseAbs().maxCoeff());
      const double triangle = alpha_.segment<3>(3 * f).sum() - pi;
      squares += triangle * triangle;
      result.constraintError = std::max(result.constraintError, std::abs(triangle));
    }
    result.gradientNorm = std::sqrt(squares);
    return result;
  }

  /// One Newton step from the state residual() last saw; false when the
  /// reduced system is not positive definite.
  bool step()
  {
    clampedCount_ = 0;
    updateHessian();
    const Eigen::VectorXd rhs = assemble();
    Eigen::VectorXd lambdaVertex = lambdaVertex_;
    if (rhs.size() > 0 && !solve(rhs, lambdaVertex))
    {
      return false;
    }
    backSubstitute(lambdaVertex);
    return true;
  }

private:
  void updateCotangents()
  {
    cotangent_ = alpha_.array().tan().inverse();
  }

  /// Diagonal of the Hessian of the Lagrangian: the energy's 2 / beta^2 plus
  /// the wheel multipliers times the second derivative -1 / sin^2 of each log
  /// sine, kept from falling below a tenth of the energy's so that the reduced
  /// system stays positive definite far from the solution.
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
        clampedCount_ += curvature < 0.1 * energyCurvature_[c];
      }
    }
  }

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
      preconditionedCG(schur_.matrix(), rhs, solver_, 1e-12, 10, solution))
    {
      return true;
    }
    if (factorizations_ == 0)
    {
      solver_.analyzePattern(schur_.matrix());
    }
    solver_.factorize(schur_.matrix());
    ++factorizations_;
    if (solver_.info() != Eigen::Success)
    {
      return false;
    }
    solution = solver_.solve(rhs);
    return solution.allFinite();
  }

  /// The angle step and triangle multipliers from the vertex multipliers,
  /// then the update, shortened to keep every angle inside (0, pi).
  void backSubstitute(const Eigen::VectorXd& lambdaVertex)
  {
    Eigen::VectorXd delta(alpha_.size());
    Eigen::VectorXd lambdaTriangle(faceCount_);
    double fraction = 1.0;
    for (int f = 0; f < faceCount_; ++f)
    {
      const Eigen::Vector3d d = inverseHessian_.segment<3>(3 * f);
      const Eigen::Vector3d a = alpha_.segment<3>(3 * f);
      const Eigen::Vector3d b1 = -energyGradient(f);
      const double b2 = pi - a.sum();
      const Eigen::Matrix<double, 6, 3> J = jacobian(f);
      const Eigen::Matrix<double, 6, 1> lambda = gather(lambdaVertex, f);
      const Eigen::Matrix<double, 6, 1> j = (J * d.asDiagonal()).rowwise().sum();
      lambdaTriangle[f] = (d.dot(b1) - b2 - j.dot(lambda)) / d.sum();
      const Eigen::Vector3d step = d.cwiseProduct(
        b1 - Eigen::Vector3d::Constant(lambdaTriangle[f]) - J.transpose() * lambda);
      delta.segment<3>(3 * f) = step;
      for (int k = 0; k < 3; ++k)
      {
        if (step[k] < 0.0)
        {
          fraction = std::min(fraction, stepToBoundary * a[k] / -step[k]);
        }
        else if (step[k] > 0.0)
        {
          fraction = std::min(fraction, stepToBoundary * (pi - a[k]) / step[k]);
        }
      }
    }
    if (std::getenv("ABF_DEBUG")) std::fprintf(stderr, "  fraction %.3g clamped %d\n", fraction, clampedCount_);
    alpha_ += fraction * delta;
    lambdaTriangle_ += fraction * (lambdaTriangle - lambdaTriangle_);
    lambdaVertex_ += fraction * (lambdaVertex - lambdaVertex_);
  }

  detail::FaceBlockMatrix schur_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver_;
  int factorizations_ = 0;
  int clampedCount_ = 0;
  Eigen::VectorXd beta_;
  Eigen::VectorXd alpha_;
  Eigen::VectorXd energyCurvature_;
  Eigen::VectorXd inverseHessian_;
  Eigen::VectorXd cotangent_;
  Eigen::VectorXd lambdaTriangle_;
  Eigen::VectorXd lambdaVertex_;
  int faceCount_;
};

/// What makes a flattening unusable (flipped: signed area <= 0, or not
/// finite), and what is only worth a word (nearly degenerate: area at most
/// 1e-12 of the mean, which the area normalisation makes the 3-D mean).
struct Quality
{
  int flipped = 0;
  int nearlyDegenerate = 0;
  bool finite = true;

  bool usable() const { return finite && flipped == 0; }
  std::string describe() const
  {
    std::ostringstream text;
    if (!finite)
    {
      text << "non-finite positions";
    }
    else
    {
      text << flipped << " flipped and " << nearlyDegenerate << " nearly degenerate triangles";
    }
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
  const double tiny = 1e-12 * detail::surfaceArea(V, F) / static_cast<double>(F.rows());
  for (int f = 0; f < static_cast<int>(F.rows()); ++f)
  {
    const double area = detail::signedArea(uv, F, f);
    quality.flipped += area <= 0.0;
    quality.nearlyDegenerate += area > 0.0 && area <= tiny;
  }
  return quality;
}

void fallBack(const Points& V, const Triangles& F, const Indices& boundary,
  const Eigen::VectorXd& angles3d, const std::string& why, FlattenResult& result)
{
  result.method = FlattenMethod::LSCM;
  result.angles = angles3d;
  result.uv = detail::flattenFreeBoundary(V, F, angles3d, boundary);
  const Quality quality = checkFlattening(V, F, result.uv);
  result.note = why + "; fell back to LSCM, which has " + quality.describe();
}
} // namespace

FlattenResult flattenABF(const Points& V, const Triangles& F, const ABFOptions& options)
{
  const auto start = Clock::now();
  const int vertexCount = static_cast<int>(V.rows());
  const Indices boundary = diskBoundaryLoop(F, vertexCount);
  if (!V.allFinite())
  {
    throw Error("flattenABF: a vertex position is not finite");
  }
  std::vector<int> interiorOfVertex(vertexCount, 0);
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

  const Eigen::VectorXd angles3d = cornerAngles(V, F);
  ABFNewton newton(
    F, optimalAngles(angles3d, F, interiorOfVertex, options), interiorOfVertex, interiorCount);
  FlattenResult result;
  const auto newtonStart = Clock::now();
  Residual residual = newton.residual();
  bool solved = true;
  const auto convergedNow = [&]
  {
    return residual.constraintError <= options.constraintTolerance &&
      residual.stationarity <= options.stationarityTolerance;
  };
  while (!convergedNow() && result.iterations < options.maxIterations)
  {
    solved = newton.step();
    ++result.iterations;
    if (!solved)
    {
      break;
    }
    residual = newton.residual();
    if (std::getenv("ABF_DEBUG")) std::fprintf(stderr, "it %d grad %.3e cons %.3e stat %.3e fact %d t %.3f\n", result.iterations, residual.gradientNorm, residual.constraintError, residual.stationarity, newton.factorizations(), secondsSince(newtonStart));
  }
  result.converged = solved && convergedNow();
  result.gradientNorm = residual.gradientNorm;
  result.constraintError = residual.constraintError;
  result.secondsPerIteration =
    result.iterations > 0 ? secondsSince(newtonStart) / result.iterations : 0.0;

  std::ostringstream why;
  if (!solved)
  {
    why << "ABF++ stopped at iteration " << result.iterations
        << ": its reduced system is not positive definite";
  }
  else if (!result.converged)
  {
    why << "ABF++ did not converge in " << options.maxIterations
        << " iterations (largest constraint residual " << residual.constraintError
        << ", stationarity " << residual.stationarity << ")";
  }
  else
  {
    result.angles = newton.angles();
    result.uv = detail::flattenFreeBoundary(V, F, result.angles, boundary);
    const Quality quality = checkFlattening(V, F, result.uv);
    std::ostringstream note;
    note << "ABF++ converged in " << result.iterations << " iterations (largest constraint residual "
         << residual.constraintError << ", stationarity " << residual.stationarity << ")";
    if (quality.usable())
    {
      note << "; its reconstruction has " << quality.describe();
      result.note = note.str();
    }
    else
    {
      why << note.str() << " but its reconstruction has " << quality.describe();
    }
  }
  if (result.note.empty())
  {
    fallBack(V, F, boundary, angles3d, why.str(), result);
  }
  result.seconds = secondsSince(start);
  return result;
}

} // namespace densecorr
