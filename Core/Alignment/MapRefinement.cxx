// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/MapRefinement.h"

#include "densecorr/DiskTopology.h"
#include "densecorr/Geometry.h"
#include "densecorr/PlanarLocator.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace densecorr
{
namespace
{
using Matrix32 = Eigen::Matrix<double, 3, 2>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
constexpr double infinity = std::numeric_limits<double>::infinity();

/// The target part's flattening undone: the plane onto the target's 3-D
/// surface, affine on each planar triangle. Past the boundary it extends the
/// closest triangle's affine map, because the two parts' boundaries share
/// only their vertices: a source vertex may lie just outside the target's
/// planar polygon, and it still needs an image and a Jacobian.
class SurfaceLift
{
public:
  /// `scale` multiplies the target's 3-D positions.
  SurfaceLift(const FlatPart& target, double scale)
    : Target(target)
    , Scale(scale)
    , Locator(target.uv, target.triangles)
    , Jacobians(static_cast<std::size_t>(target.triangles.rows()))
  {
    for (Eigen::Index f = 0; f < target.triangles.rows(); ++f)
    {
      Jacobians[f] =
        scale * surfaceJacobian(target.positions, target.uv, target.triangles, static_cast<int>(f));
    }
  }

  /// The image of planar point u and the lift's Jacobian there.
  void lift(const Eigen::Vector2d& u, Eigen::Vector3d& point, Matrix32& jacobian) const
  {
    const int f = Locator.locate(u).triangle;
    const int origin = Target.triangles(f, 0);
    jacobian = Jacobians[f];
    point = Scale * Target.positions.row(origin).transpose() +
      jacobian * (u - Target.uv.row(origin).transpose());
  }

private:
  const FlatPart& Target;
  double Scale;
  PlanarLocator Locator;
  std::vector<Matrix32> Jacobians;
};

/// Each source vertex's image on the target and the lift's Jacobian there.
struct Lifted
{
  std::vector<Eigen::Vector3d> point;
  std::vector<Matrix32> jacobian;
};

Lifted liftAll(const SurfaceLift& lift, const Points2& uv)
{
  Lifted lifted;
  lifted.point.resize(static_cast<std::size_t>(uv.rows()));
  lifted.jacobian.resize(lifted.point.size());
  for (Eigen::Index v = 0; v < uv.rows(); ++v)
  {
    lift.lift(uv.row(v).transpose(), lifted.point[v], lifted.jacobian[v]);
  }
  return lifted;
}

/// Per source triangle: the inverse of its edge matrix in a frame of its
/// own plane (its 3-D shape, as the map's domain), and its 3-D area.
struct SourceFrames
{
  std::vector<Eigen::Matrix2d> inverseEdges;
  Eigen::VectorXd area;
};

SourceFrames sourceFrames(const FlatPart& source)
{
  const Eigen::Index count = source.triangles.rows();
  SourceFrames frames{
    std::vector<Eigen::Matrix2d>(static_cast<std::size_t>(count)), Eigen::VectorXd::Zero(count)};
  for (Eigen::Index f = 0; f < count; ++f)
  {
    const Eigen::Vector3d p0 = source.positions.row(source.triangles(f, 0)).transpose();
    const Eigen::Vector3d e1 = source.positions.row(source.triangles(f, 1)).transpose() - p0;
    const Eigen::Vector3d e2 = source.positions.row(source.triangles(f, 2)).transpose() - p0;
    const double length = e1.norm();
    const double twiceArea = e1.cross(e2).norm();
    frames.inverseEdges[f].setZero();
    if (length > 0.0 && twiceArea > 0.0)
    {
      Eigen::Matrix2d edges;
      edges << length, e1.dot(e2) / length, 0.0, twiceArea / length;
      frames.inverseEdges[f] = edges.inverse();
      frames.area[f] = 0.5 * twiceArea;
    }
  }
  return frames;
}

/// The factor that gives the target part the source part's area (3-D),
/// so that the energy measures shape, not the size of one mesh against the
/// other's.
double sizeRatio(double sourceArea, const FlatPart& target)
{
  const double targetArea = sourceFrames(target).area.sum();
  return targetArea > 0.0 ? std::sqrt(sourceArea / targetArea) : 1.0;
}

/// The Jacobian of triangle f's map, from its 3-D shape to the 3-D triangle
/// of its corners' images.
Matrix32 triangleJacobian(
  const Triangles& triangles, const SourceFrames& frames, const Lifted& lifted, Eigen::Index f)
{
  Matrix32 images;
  for (int k = 0; k < 2; ++k)
  {
    images.col(k) = lifted.point[triangles(f, k + 1)] - lifted.point[triangles(f, 0)];
  }
  return images * frames.inverseEdges[f];
}

/// Symmetric Dirichlet energy of Jacobian F: tr G + tr G^-1 with G = F^T F,
/// and for a 2 by 2 G, tr G^-1 = tr G / det G.
double symmetricDirichlet(const Matrix32& F)
{
  const Eigen::Matrix2d G = F.transpose() * F;
  const double determinant = G.determinant();
  return determinant > 0.0 ? G.trace() * (1.0 + 1.0 / determinant) : infinity;
}

/// The symmetric matrix with the negative eigenvalues of `matrix` set to 0.
Matrix6 positiveSemiDefinite(const Matrix6& matrix)
{
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(matrix);
  const Vector6 values = eigen.eigenvalues().cwiseMax(0.0);
  return eigen.eigenvectors() * values.asDiagonal() * eigen.eigenvectors().transpose();
}

/// Gradient and projected Hessian of symmetricDirichlet(F) in F's entries
/// (column-major): the gradient is 2 (F - F G^-2), and the Hessian's column
/// k its derivative along the k-th entry.
void energyDerivatives(const Matrix32& F, Vector6& gradient, Matrix6& hessian)
{
  const Eigen::Matrix2d inverse = (F.transpose() * F).inverse();
  const Eigen::Matrix2d inverseSquared = inverse * inverse;
  const Matrix32 g = 2.0 * (F - F * inverseSquared);
  gradient = Eigen::Map<const Vector6>(g.data());
  for (int k = 0; k < 6; ++k)
  {
    Matrix32 D = Matrix32::Zero();
    D.data()[k] = 1.0;
    const Eigen::Matrix2d dG = D.transpose() * F + F.transpose() * D;
    const Eigen::Matrix2d dInverseSquared =
      -(inverse * dG * inverseSquared + inverseSquared * dG * inverse);
    const Matrix32 dg = 2.0 * (D - D * inverseSquared - F * dInverseSquared);
    hessian.col(k) = Eigen::Map<const Vector6>(dg.data());
  }
  hessian = positiveSemiDefinite(0.5 * (hessian + hessian.transpose()));
}

/// d(F entries) / d(planar corners): column j of F is (y1 - y0) M(0, j) +
/// (y2 - y0) M(1, j), and corner k's image moves by its lift's Jacobian.
Matrix6 chainMatrix(const Eigen::Matrix2d& inverseEdges, const Matrix32* liftJacobians[3])
{
  Matrix6 chain;
  for (int j = 0; j < 2; ++j)
  {
    const double coefficient[3] = {
      -(inverseEdges(0, j) + inverseEdges(1, j)), inverseEdges(0, j), inverseEdges(1, j)};
    for (int k = 0; k < 3; ++k)
    {
      chain.block<3, 2>(3 * j, 2 * k) = coefficient[k] * *liftJacobians[k];
    }
  }
  return chain;
}

/// The smallest t > 0 at which a t^2 + b t + c = 0 (infinity if none).
double firstPositiveRoot(double a, double b, double c)
{
  if (std::abs(a) <= 1e-14 * (std::abs(b) + std::abs(c)))
  {
    const double t = -c / b;
    return b != 0.0 && t > 0.0 ? t : infinity;
  }
  const double discriminant = b * b - 4.0 * a * c;
  if (discriminant < 0.0)
  {
    return infinity;
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double first = infinity;
  for (const double t : {q / a, q != 0.0 ? c / q : infinity})
  {
    if (t > 0.0)
    {
      first = std::min(first, t);
    }
  }
  return first;
}

/// The distortion of each source triangle's map, its corners lifted as `lifted`.
TriangleDistortion distortionOf(
  const Triangles& triangles, const SourceFrames& frames, const Lifted& lifted)
{
  const Eigen::Index count = triangles.rows();
  TriangleDistortion distortion{
    frames.area, Eigen::VectorXd(count), Eigen::VectorXd(count), Eigen::VectorXd(count)};
  for (Eigen::Index f = 0; f < count; ++f)
  {
    const Matrix32 F = triangleJacobian(triangles, frames, lifted, f);
    const Eigen::Matrix2d G = F.transpose() * F;
    const double determinant = G.determinant();
    const double root = std::sqrt(std::max(0.0, 0.25 * G.trace() * G.trace() - determinant));
    const double larger = 0.5 * G.trace() + root, smaller = 0.5 * G.trace() - root;
    distortion.energy[f] = symmetricDirichlet(F);
    distortion.logAreaScale[f] = determinant > 0.0 ? 0.5 * std::log(determinant) : -infinity;
    distortion.conformal[f] = smaller > 0.0 ? std::sqrt(larger / smaller) : infinity;
  }
  return distortion;
}

/// The Newton iteration of one part: which vertices move, the energy and
/// its derivatives in their planar positions, and the steps.
class PartRefiner
{
public:
  PartRefiner(const FlatPart& source, const FlatPart& target)
    : Source(source)
    , Frames(sourceFrames(source))
    , Lift(target, sizeRatio(Frames.area.sum(), target))
    , FreeIndex(static_cast<std::size_t>(source.uv.rows()), -1)
  {
    std::vector<bool> fixed(FreeIndex.size(), false);
    const Indices loop = diskBoundaryLoop(source.triangles, static_cast<int>(source.uv.rows()));
    for (Eigen::Index i = 0; i < loop.size(); ++i)
    {
      fixed[loop[i]] = true;
    }
    for (std::size_t v = 0; v < FreeIndex.size(); ++v)
    {
      if (!fixed[v] && source.landmark[static_cast<Eigen::Index>(v)] < 0)
      {
        FreeIndex[v] = FreeCount++;
      }
    }
  }

  int freeCount() const { return FreeCount; }

  TriangleDistortion distortion(const Lifted& lifted) const
  {
    return distortionOf(Source.triangles, Frames, lifted);
  }

  /// The energy of an isometry, the least there is: 4 times the area.
  double isometryEnergy() const { return 4.0 * Frames.area.sum(); }

  /// The images of the source part's vertices at planar positions uv.
  Lifted lift(const Points2& uv) const { return liftAll(Lift, uv); }

  /// The energy (sum of area times symmetricDirichlet) of the images `lifted`.
  double energy(const Lifted& lifted) const
  {
    double sum = 0.0;
    for (Eigen::Index f = 0; f < Source.triangles.rows(); ++f)
    {
      if (Frames.area[f] > 0.0)
      {
        sum += Frames.area[f] *
          symmetricDirichlet(triangleJacobian(Source.triangles, Frames, lifted, f));
      }
    }
    return sum;
  }

  /// The Newton direction of the free vertices (2 entries each), and the
  /// gradient it came from.
  Eigen::VectorXd newtonDirection(const Lifted& lifted, Eigen::VectorXd& gradient);

  /// uv with the free vertices moved by step times direction.
  Points2 moved(const Points2& uv, const Eigen::VectorXd& direction, double step) const
  {
    Points2 result = uv;
    for (std::size_t v = 0; v < FreeIndex.size(); ++v)
    {
      if (FreeIndex[v] >= 0)
      {
        result.row(static_cast<Eigen::Index>(v)) +=
          step * direction.segment<2>(2 * FreeIndex[v]).transpose();
      }
    }
    return result;
  }

  /// The first step along `direction` at which a planar triangle would
  /// have zero area (Smith and Schaefer 2015): each triangle's signed area
  /// is a quadratic in the step.
  double firstInversion(const Points2& uv, const Eigen::VectorXd& direction) const;

private:
  Eigen::Vector2d motion(const Eigen::VectorXd& direction, int vertex) const
  {
    return FreeIndex[vertex] >= 0 ? Eigen::Vector2d(direction.segment<2>(2 * FreeIndex[vertex]))
                                  : Eigen::Vector2d::Zero();
  }
  void assemble(const Lifted& lifted, Eigen::VectorXd& gradient);
  void factorize();

  const FlatPart& Source;
  SourceFrames Frames;
  SurfaceLift Lift;
  std::vector<int> FreeIndex;
  int FreeCount = 0;
  std::vector<Eigen::Triplet<double>> Entries;
  Eigen::SparseMatrix<double> Hessian;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> Solver;
  bool Analyzed = false;
};

void PartRefiner::assemble(const Lifted& lifted, Eigen::VectorXd& gradient)
{
  Entries.clear();
  gradient = Eigen::VectorXd::Zero(2 * FreeCount);
  for (Eigen::Index f = 0; f < Source.triangles.rows(); ++f)
  {
    if (Frames.area[f] <= 0.0)
    {
      continue;
    }
    const Eigen::Vector3i corners = Source.triangles.row(f).transpose();
    const Matrix32* jacobians[3] = {
      &lifted.jacobian[corners[0]], &lifted.jacobian[corners[1]], &lifted.jacobian[corners[2]]};
    const Matrix6 chain = chainMatrix(Frames.inverseEdges[f], jacobians);
    Vector6 g;
    Matrix6 h;
    energyDerivatives(triangleJacobian(Source.triangles, Frames, lifted, f), g, h);
    const Vector6 cornerGradient = Frames.area[f] * chain.transpose() * g;
    const Matrix6 cornerHessian = Frames.area[f] * chain.transpose() * h * chain;
    for (int a = 0; a < 3; ++a)
    {
      const int i = FreeIndex[corners[a]];
      if (i < 0)
      {
        continue;
      }
      gradient.segment<2>(2 * i) += cornerGradient.segment<2>(2 * a);
      for (int b = 0; b < 3; ++b)
      {
        const int j = FreeIndex[corners[b]];
        for (int r = 0; j >= i && r < 2; ++r)
        {
          for (int c = 0; c < 2; ++c)
          {
            Entries.emplace_back(2 * j + c, 2 * i + r, cornerHessian(2 * b + c, 2 * a + r));
          }
        }
      }
    }
  }
}

/// Factorises the assembled Hessian; where round-off leaves it singular (a
/// projected Hessian may be), adds a growing multiple of its mean diagonal.
void PartRefiner::factorize()
{
  Hessian.resize(2 * FreeCount, 2 * FreeCount);
  Hessian.setFromTriplets(Entries.begin(), Entries.end());
  if (!Analyzed)
  {
    Solver.analyzePattern(Hessian);
    Analyzed = true;
  }
  const double meanDiagonal = Hessian.diagonal().mean();
  for (double shift = 1e-10; shift < 1.0; shift *= 100.0)
  {
    Solver.setShift(shift * meanDiagonal);
    Solver.factorize(Hessian);
    if (Solver.info() == Eigen::Success)
    {
      return;
    }
  }
  throw Error("the Newton system of the map refinement cannot be factorised");
}

Eigen::VectorXd PartRefiner::newtonDirection(const Lifted& lifted, Eigen::VectorXd& gradient)
{
  assemble(lifted, gradient);
  factorize();
  return -Solver.solve(gradient);
}

double PartRefiner::firstInversion(const Points2& uv, const Eigen::VectorXd& direction) const
{
  double first = infinity;
  for (Eigen::Index f = 0; f < Source.triangles.rows(); ++f)
  {
    const Eigen::Vector3i c = Source.triangles.row(f).transpose();
    const Eigen::Vector2d d0 = motion(direction, c[0]);
    const Eigen::Vector2d d1 = motion(direction, c[1]) - d0;
    const Eigen::Vector2d d2 = motion(direction, c[2]) - d0;
    if (d1.isZero(0.0) && d2.isZero(0.0))
    {
      continue;
    }
    const Eigen::Vector2d e1 = (uv.row(c[1]) - uv.row(c[0])).transpose();
    const Eigen::Vector2d e2 = (uv.row(c[2]) - uv.row(c[0])).transpose();
    first = std::min(
      first, firstPositiveRoot(cross(d1, d2), cross(e1, d2) + cross(d1, e2), cross(e1, e2)));
  }
  return first;
}

/// Area-weighted mean and 90th percentile of the finite values.
std::pair<double, double> weightedMeanAndP90(
  const Eigen::VectorXd& values, const Eigen::VectorXd& area)
{
  std::vector<int> order;
  double total = 0.0, sum = 0.0;
  for (Eigen::Index f = 0; f < values.size(); ++f)
  {
    if (area[f] > 0.0 && std::isfinite(values[f]))
    {
      order.push_back(static_cast<int>(f));
      total += area[f];
      sum += area[f] * values[f];
    }
  }
  if (order.empty())
  {
    return {0.0, 0.0};
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  double below = 0.0;
  for (const int f : order)
  {
    below += area[f];
    if (below >= 0.9 * total)
    {
      return {sum / total, values[f]};
    }
  }
  return {sum / total, values[order.back()]};
}

/// The line search of one Newton step: from the largest fold-free step (at
/// most 1), halves it until the energy falls by Armijo's condition.
bool lineSearch(const PartRefiner& refiner, const FlatPart& source, Points2& uv, double& energy,
  Lifted& lifted, const Eigen::VectorXd& gradient, const Eigen::VectorXd& direction)
{
  const double slope = gradient.dot(direction);
  double step = std::min(1.0, 0.9 * refiner.firstInversion(uv, direction));
  for (int halving = 0; slope < 0.0 && halving < 40; ++halving, step *= 0.5)
  {
    const Points2 trial = refiner.moved(uv, direction, step);
    Lifted trialLifted = refiner.lift(trial);
    const double trialEnergy = refiner.energy(trialLifted);
    if (trialEnergy <= energy + 1e-4 * step * slope && countFlipped(source.triangles, trial) == 0)
    {
      uv = trial;
      energy = trialEnergy;
      lifted = std::move(trialLifted);
      return true;
    }
  }
  return false;
}

/// Why a part cannot be refined, or empty.
std::string reasonToSkip(const FlatPart& source, const FlatPart& target, int freeCount)
{
  if (freeCount == 0)
  {
    return "no vertex of it is free to move";
  }
  if (const int folds = countFlipped(source.triangles, source.uv))
  {
    return std::to_string(folds) + " of its planar triangles are folded";
  }
  if (const int folds = countFlipped(target.triangles, target.uv))
  {
    return "its partner's flattening has " + std::to_string(folds) + " folded triangles";
  }
  return "";
}
} // namespace

MapDistortion TriangleDistortion::summary() const
{
  MapDistortion figures;
  double ignored = 0.0;
  std::tie(figures.energy, ignored) = weightedMeanAndP90(energy, area);
  std::tie(figures.areaMean, figures.areaP90) = weightedMeanAndP90(logAreaScale.cwiseAbs(), area);
  std::tie(figures.conformalMean, figures.conformalP90) = weightedMeanAndP90(conformal, area);
  return figures;
}

TriangleDistortion measureMapDistortion(const FlatPart& source, const FlatPart& target)
{
  const SourceFrames frames = sourceFrames(source);
  const SurfaceLift lift(target, sizeRatio(frames.area.sum(), target));
  return distortionOf(source.triangles, frames, liftAll(lift, source.uv));
}

MapRefinementResult refineMap(
  const FlatPart& source, const FlatPart& target, const MapRefinementOptions& options)
{
  MapRefinementResult result;
  result.uv = source.uv;
  PartRefiner refiner(source, target);
  Lifted lifted = refiner.lift(result.uv);
  result.before = refiner.distortion(lifted);
  result.skipped = reasonToSkip(source, target, refiner.freeCount());
  result.skippedForFolds = refiner.freeCount() > 0 && !result.skipped.empty();
  double energy = result.skipped.empty() ? refiner.energy(lifted) : 0.0;
  if (result.skipped.empty() && !std::isfinite(energy))
  {
    result.skipped = "its map collapses a triangle onto a point or a line";
    result.skippedForFolds = true;
  }
  while (result.skipped.empty() && result.iterations < options.maximumIterations)
  {
    if (options.progress)
    {
      options.progress(static_cast<double>(result.iterations) / options.maximumIterations);
    }
    Eigen::VectorXd gradient;
    const Eigen::VectorXd direction = refiner.newtonDirection(lifted, gradient);
    const double previous = energy;
    if (!lineSearch(refiner, source, result.uv, energy, lifted, gradient, direction))
    {
      break;
    }
    ++result.iterations;
    const double excess = std::max(0.0, previous - refiner.isometryEnergy());
    if (previous - energy <= options.relativeDecrease * excess)
    {
      break;
    }
  }
  // `lifted` follows result.uv through every accepted step.
  result.after = result.iterations > 0 ? refiner.distortion(lifted) : result.before;
  return result;
}

} // namespace densecorr
