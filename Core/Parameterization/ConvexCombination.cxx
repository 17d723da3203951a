// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/ConvexCombination.h"

#include "densecorr/Geometry.h"

#include <Eigen/Geometry>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
/// -1 for each free vertex, else its row in `boundary`.
std::vector<int> boundaryRows(const Indices& boundary, int vertexCount)
{
  std::vector<int> row(vertexCount, -1);
  for (Eigen::Index i = 0; i < boundary.size(); ++i)
  {
    const int v = boundary[i];
    if (v < 0 || v >= vertexCount || row[v] >= 0)
    {
      std::ostringstream message;
      message << "convexCombinationMap: boundary vertex " << v
              << (v < 0 || v >= vertexCount ? " is out of range" : " is repeated");
      throw Error(message.str());
    }
    row[v] = static_cast<int>(i);
  }
  return row;
}

/// Half of a corner's mean value weight: tan(angle / 2), with the angle kept
/// inside (0, pi) so that needle and flat corners keep a finite positive weight.
double halfAngleTangent(const Eigen::RowVector3d& along, const Eigen::RowVector3d& other)
{
  const double cross = along.cross(other).norm();
  const double angle = std::clamp(std::atan2(cross, along.dot(other)), 1e-8, pi - 1e-8);
  return std::tan(0.5 * angle);
}

/// Row of free vertex i: sum_j w_ij (u_i - u_j) = 0, with the fixed
/// boundary positions moved to the right-hand side.
struct MeanValueSystem
{
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixX2d rhs;
};

/// Each corner at a free vertex adds its half-angle tangent to the weights
/// of both edges that leave it. `unknown` numbers the free vertices.
MeanValueSystem assembleMeanValueSystem(const Points& V, const Triangles& F,
  const Points2& boundaryUV, const std::vector<int>& boundaryRow, const std::vector<int>& unknown,
  int unknowns)
{
  const int vertexCount = static_cast<int>(V.rows());
  MeanValueSystem system;
  auto& entries = system.entries;
  entries.reserve(12 * F.rows());
  system.rhs = Eigen::MatrixX2d::Zero(unknowns, 2);
  std::vector<char> reached(vertexCount, 0);
  for (int f = 0; f < F.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int i = F(f, k);
      const int row = unknown[i];
      if (row < 0)
      {
        continue;
      }
      reached[i] = 1;
      const int a = F(f, (k + 1) % 3);
      const int b = F(f, (k + 2) % 3);
      const Eigen::RowVector3d toA = V.row(a) - V.row(i);
      const Eigen::RowVector3d toB = V.row(b) - V.row(i);
      const double tangent = halfAngleTangent(toA, toB);
      for (const auto& [j, edge] : {std::pair<int, double>{a, toA.norm()}, {b, toB.norm()}})
      {
        const double w = tangent / std::max(edge, 1e-300);
        entries.emplace_back(row, row, w);
        if (unknown[j] >= 0)
        {
          entries.emplace_back(row, unknown[j], -w);
        }
        else
        {
          system.rhs.row(row) += w * boundaryUV.row(boundaryRow[j]);
        }
      }
    }
  }
  for (int v = 0; v < vertexCount; ++v)
  {
    if (unknown[v] >= 0 && !reached[v])
    {
      throw Error("convexCombinationMap: free vertex " + std::to_string(v) +
        " belongs to no triangle, so nothing places it");
    }
  }
  return system;
}

Eigen::MatrixX2d solveMeanValueSystem(const MeanValueSystem& assembled, int unknowns)
{
  Eigen::SparseMatrix<double> system(unknowns, unknowns);
  system.setFromTriplets(assembled.entries.begin(), assembled.entries.end());
  // The weights are not symmetric (mean value weights differ at the two ends
  // of an edge), so Cholesky does not apply; the matrix is an M-matrix, which
  // LU factorises stably.
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  solver.compute(system);
  if (solver.info() != Eigen::Success)
  {
    throw Error(
      "convexCombinationMap: the sparse LU factorisation failed: " + solver.lastErrorMessage());
  }
  return solver.solve(assembled.rhs);
}
} // namespace

Points2 convexCombinationMap(
  const Points& V, const Triangles& F, const Indices& boundary, const Points2& boundaryUV)
{
  const int vertexCount = static_cast<int>(V.rows());
  if (boundary.size() != boundaryUV.rows() || boundary.size() < 3)
  {
    std::ostringstream message;
    message << "convexCombinationMap: " << boundary.size() << " boundary vertices and "
            << boundaryUV.rows()
            << " positions (at least 3 of each, as many positions as vertices)";
    throw Error(message.str());
  }
  const std::vector<int> boundaryRow = boundaryRows(boundary, vertexCount);
  std::vector<int> unknown(vertexCount, -1);
  int unknowns = 0;
  for (int v = 0; v < vertexCount; ++v)
  {
    unknown[v] = boundaryRow[v] < 0 ? unknowns++ : -1;
  }
  const MeanValueSystem system =
    assembleMeanValueSystem(V, F, boundaryUV, boundaryRow, unknown, unknowns);

  Points2 uv(vertexCount, 2);
  for (Eigen::Index i = 0; i < boundary.size(); ++i)
  {
    uv.row(boundary[i]) = boundaryUV.row(i);
  }
  if (unknowns == 0)
  {
    return uv;
  }
  const Eigen::MatrixX2d free = solveMeanValueSystem(system, unknowns);
  for (int v = 0; v < vertexCount; ++v)
  {
    if (unknown[v] >= 0)
    {
      uv.row(v) = free.row(unknown[v]);
    }
  }
  return uv;
}

} // namespace densecorr
