// SPDX-License-Identifier: GPL-3.0-or-later
// resolveLandmarks(): the landmarks of a file placed on a mesh.
#include "densecorr/Landmarks.h"

#include "LandmarkFormat.h"
#include "densecorr/ClosestPoint.h"

#include <array>
#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace densecorr
{

namespace
{
using detail::inQuotes;
using detail::numberText;

// Landmarks closer than this fraction of the mesh's bounding-box diagonal are
// one point: cutting there would create triangles too small to flatten.
constexpr double coincidenceTolerance = 1e-9;

/// For each point, one triangle using it, or -1 when none does.
std::vector<int> triangleOfEachVertex(const TriangleMesh& mesh)
{
  std::vector<int> triangleOf(mesh.vertexCount(), -1);
  for (int t = mesh.triangleCount() - 1; t >= 0; --t)
  {
    for (int k = 0; k < 3; ++k)
    {
      triangleOf[mesh.triangles(t, k)] = t;
    }
  }
  return triangleOf;
}

/// The context of one landmark's messages during resolution.
struct ResolveContext
{
  const LandmarkFile& file;
  Side side;
  const std::string& meshName;

  [[noreturn]] void fail(int landmark, const std::string& what) const
  {
    throw Error(file.fileName + ": landmark " + inQuotes(file.landmarks[landmark].name) + " (" +
      sideName(side) + "): " + what);
  }
};

SurfacePoint atVertex(const TriangleMesh& mesh, const std::vector<int>& triangleOf, int vertex,
  int landmark, const ResolveContext& context)
{
  if (vertex < 0 || vertex >= mesh.vertexCount())
  {
    context.fail(landmark,
      "vertex " + std::to_string(vertex) + " is out of range: " + context.meshName + " has " +
        std::to_string(mesh.vertexCount()) + " points");
  }
  const int t = triangleOf[vertex];
  if (t < 0)
  {
    context.fail(landmark,
      "vertex " + std::to_string(vertex) + " is used by no triangle of " + context.meshName);
  }
  int corner = 0;
  while (mesh.triangles(t, corner) != vertex)
  {
    ++corner;
  }
  return {vertex, t, Eigen::Vector3d::Unit(corner)};
}

SurfacePoint onFace(const TriangleMesh& mesh, const LandmarkLocation& location, int landmark,
  const ResolveContext& context)
{
  if (location.surface.triangle < 0 || location.surface.triangle >= mesh.triangleCount())
  {
    context.fail(landmark,
      "face " + std::to_string(location.surface.triangle) + " is out of range: " +
        context.meshName + " has " + std::to_string(mesh.triangleCount()) + " triangles");
  }
  return surfacePointOn(mesh, location.surface.triangle,
    location.surface.barycentric / location.surface.barycentric.sum());
}

/// The first earlier landmark within `tolerance` of each landmark, found
/// through a grid of cells as wide as the tolerance (a file may hold tens of
/// thousands of landmarks: comparing all pairs took minutes).
void requireDistinct(
  const TriangleMesh& mesh, const std::vector<SurfacePoint>& points, const ResolveContext& context)
{
  const Eigen::RowVector3d low = mesh.points.colwise().minCoeff();
  const double scale = (mesh.points.colwise().maxCoeff() - low).norm();
  const double tolerance = coincidenceTolerance * scale;
  const double cellSize = tolerance > 0.0 ? tolerance : 1.0;
  using Cell = std::array<long long, 3>;
  const auto cellOf = [&](const Eigen::Vector3d& x)
  {
    Cell cell;
    for (int k = 0; k < 3; ++k)
    {
      cell[k] = static_cast<long long>(std::floor((x[k] - low[k]) / cellSize));
    }
    return cell;
  };
  const auto hash = [](const Cell& c)
  { return std::hash<long long>()(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL); };
  std::unordered_map<Cell, std::vector<int>, decltype(hash)> grid(points.size(), hash);
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    positions.push_back(position(mesh, points[i]));
    const Cell cell = cellOf(positions[i]);
    int earliest = -1;
    for (long long dx = -1; dx <= 1; ++dx)
    {
      for (long long dy = -1; dy <= 1; ++dy)
      {
        for (long long dz = -1; dz <= 1; ++dz)
        {
          const auto found = grid.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (found == grid.end())
          {
            continue;
          }
          for (const int j : found->second)
          {
            if ((positions[i] - positions[j]).norm() <= tolerance && (earliest < 0 || j < earliest))
            {
              earliest = j;
            }
          }
        }
      }
    }
    if (earliest >= 0)
    {
      std::ostringstream where;
      where << "resolves to the same point of " << context.meshName << " as landmark "
            << inQuotes(context.file.landmarks[earliest].name) << " ("
            << positions[i].transpose().format(Eigen::IOFormat(12, 0, ", ")) << ")";
      context.fail(static_cast<int>(i), where.str());
    }
    grid[cell].push_back(static_cast<int>(i));
  }
}

/// A point landmark is snapped to the surface; one this far from the mesh
/// (in bounding-box diagonals) is a mistake (wrong units or frame), and one
/// far enough away overflows the squared distances the search compares.
constexpr double farPointLimit = 10.0;

void requireNearTheMesh(const TriangleMesh& mesh, const Eigen::Vector3d& point, int landmark,
  const ResolveContext& context)
{
  const Eigen::Vector3d low = mesh.points.colwise().minCoeff().transpose();
  const Eigen::Vector3d high = mesh.points.colwise().maxCoeff().transpose();
  const double diagonal = (high - low).norm();
  // The largest coordinate gap to the box: no squares, so no overflow.
  const double gap = (low - point).cwiseMax(point - high).cwiseMax(0.0).maxCoeff();
  if (!(gap <= farPointLimit * diagonal))
  {
    context.fail(landmark,
      "point (" + numberText(point[0]) + ", " + numberText(point[1]) + ", " + numberText(point[2]) +
        ") lies at least " + numberText(gap) + " from " + context.meshName + ", more than " +
        numberText(farPointLimit) + " times its size (bounding-box diagonal " +
        numberText(diagonal) +
        "): a point landmark must lie on or near the surface; check its coordinates and units");
  }
}
} // namespace

std::vector<SurfacePoint> resolveLandmarks(const LandmarkFile& file, Side side,
  const TriangleMesh& mesh, const std::string& meshName, std::vector<double>* snapDistances)
{
  const ResolveContext context{file, side, meshName};
  if (mesh.triangleCount() == 0)
  {
    throw Error(meshName + ": has no triangles to place the landmarks of " + file.fileName + " on");
  }
  const std::vector<int> triangleOf = triangleOfEachVertex(mesh);
  const int count = static_cast<int>(file.landmarks.size());
  std::vector<SurfacePoint> resolved(count);
  std::vector<int> snapped;
  std::vector<Eigen::Vector3d> queries;
  for (int i = 0; i < count; ++i)
  {
    const LandmarkLocation& location = file.landmarks[i].on(side);
    switch (location.kind)
    {
      case LandmarkLocation::Kind::Vertex:
        resolved[i] = atVertex(mesh, triangleOf, location.surface.vertex, i, context);
        break;
      case LandmarkLocation::Kind::Face:
        resolved[i] = onFace(mesh, location, i, context);
        break;
      case LandmarkLocation::Kind::Point:
        requireNearTheMesh(mesh, location.point, i, context);
        snapped.push_back(i);
        queries.push_back(location.point);
        break;
    }
  }
  std::vector<double> distances;
  const std::vector<SurfacePoint> closest =
    queries.empty() ? std::vector<SurfacePoint>() : closestSurfacePoints(mesh, queries, &distances);
  if (snapDistances)
  {
    snapDistances->assign(count, 0.0);
  }
  for (std::size_t k = 0; k < snapped.size(); ++k)
  {
    resolved[snapped[k]] = closest[k];
    if (snapDistances)
    {
      (*snapDistances)[snapped[k]] = distances[k];
    }
  }
  requireDistinct(mesh, resolved, context);
  return resolved;
}

} // namespace densecorr
