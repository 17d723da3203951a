// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/SuiteGenerator.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace densecorr
{

int ParameterGrid::vertex(int i, int j) const
{
  return periodic ? (i % n) * m + j % m : i * (m + 1) + j;
}

Eigen::Vector2d ParameterGrid::parameter(int v) const
{
  const int i = v / rows();
  const int j = v % rows();
  return {static_cast<double>(i) / n, static_cast<double>(j) / m};
}

TriangleMesh ParameterGrid::tessellate(const ParametricSurface& surface) const
{
  TriangleMesh mesh;
  mesh.points.resize(columns() * rows(), 3);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    const Eigen::Vector2d p = parameter(v);
    mesh.points.row(v) = surface(p.x(), p.y()).transpose();
  }
  mesh.triangles.resize(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int f = 2 * (i * m + j);
      mesh.triangles.row(f) << vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1);
      mesh.triangles.row(f + 1) << vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1);
    }
  }
  return mesh;
}

SurfacePoint ParameterGrid::locate(const Eigen::Vector2d& p) const
{
  const double x = p.x() * n;
  const double y = p.y() * m;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, n - 1);
  const int j = std::clamp(static_cast<int>(std::floor(y)), 0, m - 1);
  const double s = x - i;
  const double t = y - j;
  SurfacePoint point;
  if (s >= t)
  {
    point.triangle = 2 * (i * m + j);
    point.barycentric = Eigen::Vector3d(1.0 - s, s - t, t);
  }
  else
  {
    point.triangle = 2 * (i * m + j) + 1;
    point.barycentric = Eigen::Vector3d(1.0 - t, s, t - s);
  }
  return point;
}

MeshMap parameterMap(const ParameterGrid& from, const ParameterGrid& to, const TriangleMesh& target)
{
  const int count = from.columns() * from.rows();
  MeshMap map;
  map.triangle.resize(count);
  map.barycentric.resize(count, 3);
  map.point.resize(count, 3);
  for (int v = 0; v < count; ++v)
  {
    const SurfacePoint p = to.locate(from.parameter(v));
    map.triangle[v] = p.triangle;
    map.barycentric.row(v) = p.barycentric.transpose();
    map.point.row(v) = position(target, p).transpose();
  }
  return map;
}

namespace
{
constexpr double pi = 3.14159265358979323846;

LandmarkLocation vertexLocation(int vertex)
{
  LandmarkLocation location;
  location.vertex = vertex;
  return location;
}

/// A landmark at parameter (i / divisions, j / divisions) of both grids;
/// each grid's n and m must be multiples of `divisions`.
Landmark gridLandmark(const std::string& name, int i, int j, int divisions,
  const ParameterGrid& source, const ParameterGrid& target)
{
  Landmark landmark;
  landmark.name = name;
  landmark.source =
    vertexLocation(source.vertex(i * source.n / divisions, j * source.m / divisions));
  landmark.target =
    vertexLocation(target.vertex(i * target.n / divisions, j * target.m / divisions));
  return landmark;
}

SuiteCase makeCase(const ParameterGrid& source, const ParameterGrid& target,
  const ParametricSurface& sourceSurface, const ParametricSurface& targetSurface)
{
  SuiteCase c;
  c.source = source.tessellate(sourceSurface);
  c.target = target.tessellate(targetSurface);
  c.sourceToTarget = parameterMap(source, target, c.target);
  c.targetToSource = parameterMap(target, source, c.source);
  for (int v = 0; v < c.source.vertexCount(); ++v)
  {
    SurfacePoint p;
    p.triangle = c.sourceToTarget.triangle[v];
    p.barycentric = c.sourceToTarget.barycentric.row(v).transpose();
    c.truth.truth.push_back(p);
  }
  return c;
}

/// Torus, R = 1, r = 0.4. The cut graph: the parameter lines u = 0, 1/2 and
/// v = 0 (outer equator), 1/2 (inner equator) bound 4 patches; landmarks at
/// their crossings and every 1/8 turn along the equators, every 1/4 turn
/// along the meridians, so that each geodesic segment is short and unique.
SuiteCase torusCase(SuiteSize size)
{
  const int scale = size == SuiteSize::Small ? 1 : 4;
  const ParameterGrid source{32 * scale, 16 * scale, true};
  const ParameterGrid target{40 * scale, 24 * scale, true};
  const auto torus = [](double u, double v)
  {
    const double a = 2.0 * pi * u;
    const double b = 2.0 * pi * v;
    return Eigen::Vector3d((1.0 + 0.4 * std::cos(b)) * std::cos(a),
      (1.0 + 0.4 * std::cos(b)) * std::sin(a), 0.4 * std::sin(b));
  };
  const auto warped = [torus](double u, double v)
  {
    const Eigen::Vector3d p = torus(u, v);
    return Eigen::Vector3d(
      1.25 * p.x() + 0.2 * p.z() * p.z(), 0.8 * p.y(), p.z() * (1.0 + 0.25 * p.x()));
  };
  SuiteCase c = makeCase(source, target, torus, warped);
  c.name = "torus";
  c.description = "torus (R 1, r 0.4) against a finer tessellation, stretched 1.25 x 0.8 and "
                  "sheared; cut graph of 4 patches along u = 0, 1/2 and both equators";
  c.genus = 1;
  // Landmark (i, j) at parameter (i / 8, j / 4): on the cut graph when
  // i is 0 or 4 (meridians) or j is 0 or 2 (equators).
  std::vector<std::vector<int>> index(8, std::vector<int>(4, -1));
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      if (i % 4 == 0 || j % 2 == 0)
      {
        index[i][j] = static_cast<int>(c.landmarks.landmarks.size());
        c.landmarks.landmarks.push_back(gridLandmark(
          "u" + std::to_string(i) + "_v" + std::to_string(j), i, 2 * j, 8, source, target));
      }
    }
  }
  // Each patch [i0, i0 + 4] x [j0, j0 + 2] (in landmark steps), walked round.
  for (const int i0 : {0, 4})
  {
    for (const int j0 : {0, 2})
    {
      std::vector<int> path;
      for (int i = i0; i < i0 + 4; ++i)
      {
        path.push_back(index[i][j0]);
      }
      path.push_back(index[(i0 + 4) % 8][j0]);
      path.push_back(index[(i0 + 4) % 8][j0 + 1]);
      for (int i = i0 + 4; i > i0; --i)
      {
        path.push_back(index[i % 8][(j0 + 2) % 4]);
      }
      path.push_back(index[i0][(j0 + 2) % 4]);
      path.push_back(index[i0][j0 + 1]);
      c.landmarks.closedPaths.push_back(path);
    }
  }
  return c;
}

/// A unit square sheet with a gentle ripple, against a finer one rolled
/// through 144 degrees about the v axis and stretched up to 1.3 times along
/// v: a bend (isometric) plus a non-isometric stretch. A disk: no paths;
/// landmarks at the corners and the centre.
SuiteCase sheetCase(SuiteSize size)
{
  const int scale = size == SuiteSize::Small ? 1 : 4;
  const ParameterGrid source{40 * scale, 40 * scale, false};
  const ParameterGrid target{48 * scale, 48 * scale, false};
  const auto ripple = [](double u, double v)
  { return Eigen::Vector3d(u, v, 0.05 * std::sin(pi * u) * std::sin(pi * v)); };
  const auto bent = [](double u, double v)
  {
    const double angle = 0.8 * pi;
    const double radius = 1.0 / angle;
    return Eigen::Vector3d(
      radius * std::sin(angle * u), v * (1.0 + 0.3 * u), radius * (1.0 - std::cos(angle * u)));
  };
  SuiteCase c = makeCase(source, target, ripple, bent);
  c.name = "sheet_bend";
  c.description = "rippled unit square against a finer one rolled through 144 degrees and "
                  "stretched up to 1.3 times; a disk, no paths";
  c.genus = 0;
  const char* names[] = {"corner_00", "corner_10", "corner_11", "corner_01"};
  const int corners[4][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  for (int k = 0; k < 4; ++k)
  {
    c.landmarks.landmarks.push_back(
      gridLandmark(names[k], corners[k][0], corners[k][1], 4, source, target));
  }
  c.landmarks.landmarks.push_back(gridLandmark("centre", 2, 2, 4, source, target));
  return c;
}
} // namespace

std::vector<SuiteCase> generateSuite(SuiteSize size)
{
  return {torusCase(size), sheetCase(size)};
}

} // namespace densecorr
