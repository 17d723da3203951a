// SPDX-License-Identifier: GPL-3.0-or-later
// Maps with known answers for the evaluation tests.
#ifndef DenseCorrTestMaps_h
#define DenseCorrTestMaps_h

#include "densecorr/Isopoints.h"

namespace densecorr::testing
{

/// The identity map of a mesh: each vertex at a corner of one of its triangles.
inline MeshMap identityMap(const TriangleMesh& mesh)
{
  MeshMap map;
  map.triangle = Indices::Constant(mesh.vertexCount(), -1);
  map.barycentric = Points::Zero(mesh.vertexCount(), 3);
  map.point = mesh.points;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int v = mesh.triangles(f, k);
      map.triangle[v] = f;
      map.barycentric.row(v) = Eigen::RowVector3d::Unit(k);
    }
  }
  return map;
}

} // namespace densecorr::testing

#endif
