// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/AngleReconstruction.h"

#include "FaceBlockMatrix.h"
#include "FreeBoundary.h"
#include "densecorr/DiskTopology.h"
#include "densecorr/Geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace densecorr
{

namespace
{
constexpr double smallestAngle = 1e-6;

/// Rows of one triangle's conformal residual sum_j e_j z_j / sqrt(area),
/// with e_j = q_{j+2} - q_{j+1} the edge opposite corner j of the triangle
/// q that the angles define and z_j = u_j + i v_j (real part in row 0).
/// Dividing by sqrt(area) makes the squared residual the triangle's
/// conformal energy, independent of its size and of which corner comes first.
Eigen::Matrix<double, 2, 6> conformalRows(double a0, double a1, double a2)
{
  a0 = std::clamp(a0, smallestAngle, pi - smallestAngle);
  a1 = std::clamp(a1, smallestAngle, pi - smallestAngle);
  a2 = std::clamp(a2, smallestAngle, pi - smallestAngle);
  // Law of sines: the edge opposite a corner is proportional to its sine.
  const double s0 = std::sin(a0);
  const double s1 = std::sin(a1);
  const double s2 = std::sin(a2);
  const double longest = std::max({s0, s1, s2});
  const Eigen::Vector2d q0(0.0, 0.0);
  const Eigen::Vector2d q1(s2 / longest, 0.0);
  const Eigen::Vector2d q2 = (s1 / longest) * Eigen::Vector2d(std::cos(a0), std::sin(a0));
  const double area = 0.5 * q1.x() * q2.y();
  const std::array<Eigen::Vector2d, 3> edge{q2 - q1, q0 - q2, q1 - q0};
  const double scale = 1.0 / std::sqrt(area);
  Eigen::Matrix<double, 2, 6> rows;
  for (int j = 0; j < 3; ++j)
  {
    rows.block<2, 2>(0, 2 * j) << edge[j].x(), -edge[j].y(), edge[j].y(), edge[j].x();
  }
  return scale * rows;
}

void checkPins(const Indices& pinned, const Points2& pinnedUV, int vertexCount)
{
  if (pinned.size() != pinnedUV.rows())
  {
    std::ostringstream message;
    message << "reconstructFromAngles: " << pinned.size() << " pinned vertices but "
            << pinnedUV.rows() << " pinned positions";
    throw Error(message.str());
  }
  if (pinned.size() < 2)
  {
    throw Error("reconstructFromAngles: at least two pinned vertices are needed to fix the "
                "similarity that angles leave free");
  }
  std::vector<char> seen(vertexCount, 0);
  for (Eigen::Index i = 0; i < pinned.size(); ++i)
  {
    const int v = pinned[i];
    if (v < 0 || v >= vertexCount)
    {
      std::ostringstream message;
      message << "reconstructFromAngles: pinned vertex " << v << " is not one of the "
              << vertexCount << " vertices of the triangles";
      throw Error(message.str());
    }
    if (seen[v])
    {
      std::ostringstream message;
      message << "reconstructFromAngles: vertex " << v << " is pinned twice";
      throw Error(message.str());
    }
    seen[v] = 1;
  }
  if (!pinnedUV.allFinite())
  {
    throw Error("reconstructFromAngles: a pinned position is not finite");
  }
  const Eigen::RowVector2d first = pinnedUV.row(0);
  if (((pinnedUV.rowwise() - first).rowwise().squaredNorm().array() == 0.0).all())
  {
    throw Error("reconstructFromAngles: all pins are at one point, which collapses the result");
  }
}

void checkAngles(const Triangles& F, const Eigen::VectorXd& angles)
{
  if (F.rows() == 0 || F.minCoeff() < 0)
  {
    throw Error("reconstructFromAngles: no triangles, or a negative vertex index");
  }
  if (angles.size() != 3 * F.rows())
  {
    std::ostringstream message;
    message << "reconstructFromAngles: " << angles.size() << " angles for " << F.rows()
            << " triangles; expected 3 per triangle";
    throw Error(message.str());
  }
  if (!angles.allFinite())
  {
    throw Error("reconstructFromAngles: an angle is not finite");
  }
}

/// The free vertices, numbered in order; -1 for a pinned one.
struct Unknowns
{
  std::vector<int> ofVertex;
  int count = 0;
};

Unknowns numberUnknowns(const Triangles& F, const Indices& pinned, int vertexCount)
{
  Unknowns unknowns;
  unknowns.ofVertex.assign(vertexCount, 0);
  for (Eigen::Index i = 0; i < pinned.size(); ++i)
  {
    unknowns.ofVertex[pinned[i]] = -1;
  }
  std::vector<char> used(vertexCount, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    used[F(f, 0)] = used[F(f, 1)] = used[F(f, 2)] = 1;
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    if (unknowns.ofVertex[v] < 0)
    {
      continue;
    }
    if (!used[v])
    {
      std::ostringstream message;
      message << "reconstructFromAngles: vertex " << v
              << " is neither pinned nor used by a triangle";
      throw Error(message.str());
    }
    unknowns.ofVertex[v] = unknowns.count++;
  }
  return unknowns;
}

/// Adds each triangle's conformal energy to `normal` (the normal equations
/// of the least-squares problem); returns their right-hand side, where the
/// pinned positions `uv` go.
Eigen::VectorXd assembleConformalSystem(const Triangles& F, const Eigen::VectorXd& angles,
  const Points2& uv, int unknownCount, detail::FaceBlockMatrix& normal)
{
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * unknownCount);
  for (int f = 0; f < static_cast<int>(F.rows()); ++f)
  {
    const auto rows = conformalRows(angles[3 * f], angles[3 * f + 1], angles[3 * f + 2]);
    const Eigen::Matrix<double, 6, 6> block = rows.transpose() * rows;
    normal.add(f, block);
    for (int k = 0; k < 3; ++k)
    {
      const int row = normal.unknown(f, k);
      if (row < 0)
      {
        continue;
      }
      for (int j = 0; j < 3; ++j)
      {
        if (normal.unknown(f, j) < 0)
        {
          rhs.segment<2>(2 * row) -= block.block<2, 2>(2 * k, 2 * j) * uv.row(F(f, j)).transpose();
        }
      }
    }
  }
  return rhs;
}
} // namespace

Eigen::VectorXd cornerAngles(const Points& V, const Triangles& F)
{
  Eigen::VectorXd angles(3 * F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f)
  {
    std::array<double, 3> angle{};
    std::array<bool, 3> defined{};
    double definedSum = 0.0;
    int undefinedCount = 0;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::RowVector3d p = V.row(F(f, k));
      const Eigen::RowVector3d a = V.row(F(f, (k + 1) % 3)) - p;
      const Eigen::RowVector3d b = V.row(F(f, (k + 2) % 3)) - p;
      defined[k] = a.squaredNorm() > 0.0 && b.squaredNorm() > 0.0;
      if (defined[k])
      {
        // atan2 stays accurate for angles near 0 and pi, where acos does not.
        angle[k] = std::atan2(a.cross(b).norm(), a.dot(b));
        definedSum += angle[k];
      }
      else
      {
        ++undefinedCount;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      angles[3 * f + k] = defined[k] ? angle[k] : std::max(0.0, pi - definedSum) / undefinedCount;
    }
  }
  return angles;
}

Points2 reconstructFromAngles(
  const Triangles& F, const Eigen::VectorXd& angles, const Indices& pinned, const Points2& pinnedUV)
{
  return detail::reconstructFromAngles(F, angles, pinned, pinnedUV, {});
}

Points2 flattenLSCM(const Points& V, const Triangles& F)
{
  const Indices boundary = diskBoundaryLoop(F, static_cast<int>(V.rows()));
  // In the order flattenABF factorises in, so that its fallback to LSCM is
  // this very flattening.
  return detail::flattenFreeBoundary(
    V, F, cornerAngles(V, F), boundary, detail::vertexOrdering(F, static_cast<int>(V.rows())));
}

namespace detail
{

Points2 reconstructFromAngles(const Triangles& F, const Eigen::VectorXd& angles,
  const Indices& pinned, const Points2& pinnedUV, const std::vector<int>& vertexOrder)
{
  checkAngles(F, angles);
  const int vertexCount = F.maxCoeff() + 1;
  checkPins(pinned, pinnedUV, vertexCount);

  const Unknowns unknowns = numberUnknowns(F, pinned, vertexCount);
  const std::vector<int>& unknownOfVertex = unknowns.ofVertex;
  const int unknownCount = unknowns.count;
  Points2 uv = Points2::Zero(vertexCount, 2);
  for (Eigen::Index i = 0; i < pinned.size(); ++i)
  {
    uv.row(pinned[i]) = pinnedUV.row(i);
  }
  if (unknownCount == 0)
  {
    return uv;
  }

  detail::FaceBlockMatrix normal(F, unknownOfVertex, unknownCount);
  const Eigen::VectorXd rhs = assembleConformalSystem(F, angles, uv, unknownCount, normal);
  const detail::SparseCholesky solver(
    normal.matrix(), unknownOrdering(vertexOrder, unknownOfVertex));
  if (solver.info() != Eigen::Success)
  {
    throw Error("reconstructFromAngles: the least-squares system is singular (are the pins on "
                "one connected piece with every triangle?)");
  }
  const Eigen::VectorXd solution = solver.solve(rhs);
  for (int v = 0; v < vertexCount; ++v)
  {
    if (unknownOfVertex[v] >= 0)
    {
      uv.row(v) = solution.segment<2>(2 * unknownOfVertex[v]).transpose();
    }
  }
  return uv;
}

Points2 flattenFreeBoundary(const Points& V, const Triangles& F, const Eigen::VectorXd& angles,
  const Indices& boundary, const std::vector<int>& vertexOrder)
{
  const auto farthestFrom = [&](int from)
  {
    int best = boundary[0];
    double bestDistance = -1.0;
    for (Eigen::Index i = 0; i < boundary.size(); ++i)
    {
      const double distance = (V.row(boundary[i]) - V.row(from)).squaredNorm();
      if (distance > bestDistance)
      {
        bestDistance = distance;
        best = boundary[i];
      }
    }
    return best;
  };
  const int second = farthestFrom(boundary[0]);
  const int first = farthestFrom(second);
  Indices pinned(2);
  pinned << first, second;
  Points2 pinnedUV(2, 2);
  const double distance = (V.row(first) - V.row(second)).norm();
  pinnedUV << 0.0, 0.0, distance > 0.0 ? distance : 1.0, 0.0;
  Points2 uv = reconstructFromAngles(F, angles, pinned, pinnedUV, vertexOrder);

  const double planarArea = totalSignedArea(F, uv);
  const double area = surfaceArea(V, F);
  if (planarArea > 0.0 && area > 0.0)
  {
    uv *= std::sqrt(area / planarArea);
  }
  return uv;
}

} // namespace detail

} // namespace densecorr
