// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Isopoints.h"

#include "densecorr/ClosestPoint.h"
#include "densecorr/HalfedgeTopology.h"

#include <cmath>
#include <string>

namespace densecorr
{

namespace
{
Eigen::Vector3d pointOf(const TriangleMesh& mesh, int v)
{
  return mesh.points.row(v).transpose();
}

void requireImage(const MeshMap& map, int v, std::size_t isopoint)
{
  if (v >= map.triangle.size() || map.triangle[v] < 0)
  {
    throw Error("isopoint " + std::to_string(isopoint) + ": source vertex " + std::to_string(v) +
      " has no image on the target (TargetCellId -1 or missing)");
  }
}
} // namespace

Eigen::VectorXd isocurveLevels(const Eigen::VectorXd& distance, int count)
{
  if (count < 1)
  {
    throw Error(
      "isocurves: the number of isocurves must be at least 1, not " + std::to_string(count));
  }
  double largest = 0.0;
  for (const double d : distance)
  {
    if (std::isfinite(d) && d > largest)
    {
      largest = d;
    }
  }
  if (largest <= 0.0)
  {
    throw Error("isocurves: no vertex is at a positive, finite distance from the seed");
  }
  return Eigen::VectorXd::LinSpaced(count, 1, count) * (largest / (count + 1));
}

std::vector<Isopoint> extractIsopoints(
  const TriangleMesh& mesh, const Eigen::VectorXd& distance, const Eigen::VectorXd& levels)
{
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  std::vector<Isopoint> isopoints;
  for (int level = 0; level < levels.size(); ++level)
  {
    const double value = levels[level];
    for (int v = 0; v < mesh.vertexCount(); ++v)
    {
      if (distance[v] == value && topology.outgoing(v) >= 0)
      {
        isopoints.push_back({v, -1, 0.0, level, pointOf(mesh, v)});
      }
    }
    for (int h = 0; h < topology.halfedgeCount(); ++h)
    {
      // Each edge once: the half-edge with the larger twin, or a boundary one.
      if (topology.opposite(h) >= 0 && topology.opposite(h) < h)
      {
        continue;
      }
      const int a = topology.tail(h);
      const int b = topology.head(h);
      const double da = distance[a];
      const double db = distance[b];
      if (std::isfinite(da) && std::isfinite(db) && (da - value) * (db - value) < 0.0)
      {
        const double t = (value - da) / (db - da);
        isopoints.push_back({a, b, t, level, (1.0 - t) * pointOf(mesh, a) + t * pointOf(mesh, b)});
      }
    }
  }
  return isopoints;
}

std::vector<SurfacePoint> carryIsopoints(
  const std::vector<Isopoint>& isopoints, const MeshMap& sourceToTarget, const TriangleMesh& target)
{
  const ClosestPointIndex index(target);
  std::vector<SurfacePoint> carried;
  carried.reserve(isopoints.size());
  for (std::size_t i = 0; i < isopoints.size(); ++i)
  {
    const Isopoint& p = isopoints[i];
    requireImage(sourceToTarget, p.edgeTail, i);
    if (p.isVertex())
    {
      SurfacePoint image;
      image.triangle = sourceToTarget.triangle[p.edgeTail];
      image.barycentric = sourceToTarget.barycentric.row(p.edgeTail).transpose();
      carried.push_back(image);
      continue;
    }
    requireImage(sourceToTarget, p.edgeHead, i);
    const Eigen::Vector3d blend = (1.0 - p.t) * sourceToTarget.point.row(p.edgeTail).transpose() +
      p.t * sourceToTarget.point.row(p.edgeHead).transpose();
    carried.push_back(index.closest(blend).point);
  }
  return carried;
}

std::vector<SurfacePoint> projectOntoSurface(const TriangleMesh& mesh, const Points& queries)
{
  if (mesh.triangleCount() == 0)
  {
    throw Error("projectOntoSurface: the mesh has no triangles");
  }
  const ClosestPointIndex index(mesh);
  std::vector<SurfacePoint> points;
  points.reserve(static_cast<std::size_t>(queries.rows()));
  for (Eigen::Index q = 0; q < queries.rows(); ++q)
  {
    points.push_back(index.closest(queries.row(q).transpose()).point);
  }
  return points;
}

TriangleMesh deformedTarget(const TriangleMesh& target, const MeshMap& targetToSource)
{
  TriangleMesh deformed = target;
  for (int v = 0; v < target.vertexCount() && v < targetToSource.triangle.size(); ++v)
  {
    if (targetToSource.triangle[v] >= 0)
    {
      deformed.points.row(v) = targetToSource.point.row(v);
    }
  }
  return deformed;
}

Eigen::VectorXd isopointErrors(const std::vector<Isopoint>& isopoints,
  const std::vector<SurfacePoint>& carried, const TriangleMesh& deformed)
{
  Eigen::VectorXd errors(static_cast<Eigen::Index>(isopoints.size()));
  for (std::size_t i = 0; i < isopoints.size(); ++i)
  {
    // Same triangle and weights, on the moved corners: position() of a face
    // point, whatever its `vertex`.
    SurfacePoint onDeformed = carried[i];
    onDeformed.vertex = -1;
    errors[static_cast<Eigen::Index>(i)] =
      (position(deformed, onDeformed) - isopoints[i].position).norm();
  }
  return errors;
}

IsopointEvaluation evaluateIsopoints(const TriangleMesh& source, const TriangleMesh& target,
  const MeshMap& sourceToTarget, const MeshMap& targetToSource, const Eigen::VectorXd& distance,
  const IsopointOptions& options)
{
  IsopointEvaluation result;
  result.levels = isocurveLevels(distance, options.isocurves);
  result.sourceIsopoints = extractIsopoints(source, distance, result.levels);
  result.targetIsopoints = carryIsopoints(result.sourceIsopoints, sourceToTarget, target);
  result.targetPositions.reserve(result.targetIsopoints.size());
  for (const SurfacePoint& p : result.targetIsopoints)
  {
    result.targetPositions.push_back(position(target, p));
  }
  result.deformed = deformedTarget(target, targetToSource);
  result.errors = isopointErrors(result.sourceIsopoints, result.targetIsopoints, result.deformed);
  return result;
}

} // namespace densecorr
