// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Distortion.h"

#include "FreeBoundary.h"
#include "densecorr/AngleReconstruction.h"
#include "densecorr/Geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace densecorr
{

namespace
{
void checkSizes(const Points& V, const Triangles& F, const Points2& uv)
{
  if (uv.rows() != V.rows())
  {
    std::ostringstream message;
    message << "measureDistortion: " << uv.rows() << " planar positions for " << V.rows()
            << " vertices";
    throw Error(message.str());
  }
  if (F.rows() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows()))
  {
    throw Error("measureDistortion: a triangle refers to a vertex that does not exist");
  }
  if (!uv.allFinite())
  {
    throw Error("measureDistortion: a planar position is not finite");
  }
}

double planarAngle(const Points2& uv, const Triangles& F, Eigen::Index f, int k)
{
  const Eigen::RowVector2d p = uv.row(F(f, k));
  const Eigen::RowVector2d a = uv.row(F(f, (k + 1) % 3)) - p;
  const Eigen::RowVector2d b = uv.row(F(f, (k + 2) % 3)) - p;
  return std::atan2(std::abs(cross(a, b)), a.dot(b));
}

double totalPlanarArea(const Triangles& F, const Points2& uv)
{
  double planarArea = 0.0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    planarArea += std::abs(signedArea(F, uv, static_cast<int>(f)));
  }
  return planarArea;
}

struct FaceStretch
{
  double l2;
  double linf;
  /// The face's share of the area-weighted sum of squared L2 stretches.
  double weightedSquare;
};

/// Sander et al. 2001's stretch of face `f`, whose planar signed area in
/// `scaled` is `area`.
FaceStretch faceStretch(
  const Points& V, const Triangles& F, const Points2& scaled, int f, double area)
{
  // The partial derivatives of the 3-D position with respect to the planar
  // coordinates (s, t).
  Eigen::Vector3d ds = Eigen::Vector3d::Zero();
  Eigen::Vector3d dt = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector3d q = V.row(F(f, k)).transpose();
    const Eigen::RowVector2d next = scaled.row(F(f, (k + 1) % 3));
    const Eigen::RowVector2d last = scaled.row(F(f, (k + 2) % 3));
    ds += q * (next.y() - last.y());
    dt += q * (last.x() - next.x());
  }
  const Eigen::Vector3d q0 = V.row(F(f, 0)).transpose();
  const double area3 =
    0.5 * (V.row(F(f, 1)).transpose() - q0).cross(V.row(F(f, 2)).transpose() - q0).norm();
  if (area == 0.0)
  {
    const double infinity = std::numeric_limits<double>::infinity();
    return {infinity, infinity, area3 > 0.0 ? infinity : 0.0};
  }
  ds /= 2.0 * area;
  dt /= 2.0 * area;
  const double a = ds.squaredNorm();
  const double b = ds.dot(dt);
  const double c = dt.squaredNorm();
  const double root = std::sqrt((a - c) * (a - c) + 4.0 * b * b);
  return {std::sqrt(0.5 * (a + c)), std::sqrt(0.5 * (a + c + root)), 0.5 * (a + c) * area3};
}

/// The mean and largest difference between the planar corner angles and
/// the surface's.
void measureAngleErrors(
  const Points& V, const Triangles& F, const Points2& scaled, Distortion& result)
{
  const int faceCount = static_cast<int>(F.rows());
  const Eigen::VectorXd angles = cornerAngles(V, F);
  double errorSum = 0.0;
  for (int f = 0; f < faceCount; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double error = std::abs(planarAngle(scaled, F, f, k) - angles[3 * f + k]);
      errorSum += error;
      result.angleErrorMax = std::max(result.angleErrorMax, error);
    }
  }
  result.angleErrorMean = errorSum / (3.0 * faceCount);
}
} // namespace

Distortion measureDistortion(
  const Points& V, const Triangles& F, const Points2& uv, double relativeEpsilon)
{
  checkSizes(V, F, uv);
  const int faceCount = static_cast<int>(F.rows());
  Distortion result;
  result.faceStretchL2.resize(faceCount);
  result.faceStretchLinf.resize(faceCount);
  if (faceCount == 0)
  {
    return result;
  }

  const double planarArea = totalPlanarArea(F, uv);
  const double surface = surfaceArea(V, F);
  result.uvScale = planarArea > 0.0 ? std::sqrt(surface / planarArea) : 1.0;
  const Points2 scaled = result.uvScale * uv;
  const double degenerateArea = relativeEpsilon * surface / faceCount;
  // Of the given positions, not the scaled ones: scaling rounds.
  result.flippedCount = countFlipped(F, uv);

  double weightedSquares = 0.0;
  for (int f = 0; f < faceCount; ++f)
  {
    const double area = signedArea(F, scaled, f);
    result.degenerateCount += std::abs(area) <= degenerateArea ? 1 : 0;
    const FaceStretch stretch = faceStretch(V, F, scaled, f, area);
    result.faceStretchL2[f] = stretch.l2;
    result.faceStretchLinf[f] = stretch.linf;
    weightedSquares += stretch.weightedSquare;
  }
  result.stretchL2 = surface > 0.0 ? std::sqrt(weightedSquares / surface) : 0.0;
  result.stretchLinf = result.faceStretchLinf.maxCoeff();

  measureAngleErrors(V, F, scaled, result);
  return result;
}

} // namespace densecorr
