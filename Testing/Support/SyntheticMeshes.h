// SPDX-License-Identifier: GPL-3.0-or-later
// Parametric meshes with known geometry and topology for the tests.
#ifndef SyntheticMeshes_h
#define SyntheticMeshes_h

#include "densecorr/Mesh.h"

#include <Eigen/Geometry>

#include <cmath>

namespace densecorr::testing
{

/// A torus around the z axis: tube radius `r` at distance `R`, with `n`
/// segments around the axis and `m` around the tube. Vertex (i, j) is
/// i * m + j, at angle 2 pi i / n around the axis, 2 pi j / m around the tube
/// (j = 0 on the outer equator).
inline TriangleMesh torus(double R, double r, int n, int m)
{
  TriangleMesh mesh;
  mesh.points.resize(n * m, 3);
  mesh.triangles.resize(2 * n * m, 3);
  for (int i = 0; i < n; ++i)
  {
    const double u = 2.0 * M_PI * i / n;
    for (int j = 0; j < m; ++j)
    {
      const double v = 2.0 * M_PI * j / m;
      mesh.points.row(i * m + j) << (R + r * std::cos(v)) * std::cos(u),
        (R + r * std::cos(v)) * std::sin(u), r * std::sin(v);
      const int a = i * m + j;
      const int b = ((i + 1) % n) * m + j;
      const int c = ((i + 1) % n) * m + (j + 1) % m;
      const int d = i * m + (j + 1) % m;
      mesh.triangles.row(2 * a) << a, b, c;
      mesh.triangles.row(2 * a + 1) << a, c, d;
    }
  }
  return mesh;
}

/// A flat grid of nx by ny squares of size h in the z = 0 plane, each split
/// into two triangles; vertex (i, j) is j * (nx + 1) + i.
inline TriangleMesh grid(int nx, int ny, double h)
{
  TriangleMesh mesh;
  mesh.points.resize((nx + 1) * (ny + 1), 3);
  mesh.triangles.resize(2 * nx * ny, 3);
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      mesh.points.row(j * (nx + 1) + i) << i * h, j * h, 0.0;
    }
  }
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = j * (nx + 1) + i;
      const int f = 2 * (j * nx + i);
      mesh.triangles.row(f) << a, a + 1, a + nx + 2;
      mesh.triangles.row(f + 1) << a, a + nx + 2, a + nx + 1;
    }
  }
  return mesh;
}

/// A latitude-longitude sphere with `around` points per ring and `rings`
/// bands, point (theta, phi) placed at place(theta, phi) (a row vector), the
/// poles first: a closed genus-0 mesh of 2 around (rings - 1) triangles.
template <typename Place>
TriangleMesh latitudeLongitudeSphere(int around, int rings, Place place)
{
  TriangleMesh mesh;
  mesh.points.resize(2 + around * (rings - 1), 3);
  mesh.points.row(0) = place(0.0, 0.0);
  mesh.points.row(1) = place(M_PI, 0.0);
  auto vertex = [&](int ring, int i) { return 2 + (ring - 1) * around + (i % around); };
  for (int ring = 1; ring < rings; ++ring)
  {
    for (int i = 0; i < around; ++i)
    {
      mesh.points.row(vertex(ring, i)) = place(M_PI * ring / rings, 2 * M_PI * i / around);
    }
  }
  mesh.triangles.resize(2 * around * (rings - 1), 3);
  int f = 0;
  for (int i = 0; i < around; ++i)
  {
    mesh.triangles.row(f++) << 0, vertex(1, i), vertex(1, i + 1);
    mesh.triangles.row(f++) << 1, vertex(rings - 1, i + 1), vertex(rings - 1, i);
    for (int ring = 1; ring + 1 < rings; ++ring)
    {
      mesh.triangles.row(f++) << vertex(ring, i), vertex(ring + 1, i), vertex(ring + 1, i + 1);
      mesh.triangles.row(f++) << vertex(ring, i), vertex(ring + 1, i + 1), vertex(ring, i + 1);
    }
  }
  return mesh;
}

/// Total area of the mesh's triangles.
inline double surfaceArea(const TriangleMesh& mesh)
{
  double area = 0.0;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const Eigen::Vector3d a = mesh.points.row(mesh.triangles(f, 0));
    const Eigen::Vector3d b = mesh.points.row(mesh.triangles(f, 1));
    const Eigen::Vector3d c = mesh.points.row(mesh.triangles(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

} // namespace densecorr::testing

#endif
