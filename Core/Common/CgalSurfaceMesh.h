// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core: a TriangleMesh as CGAL's Surface_mesh, for the CGAL
// algorithms the stages use. Not installed: CGAL stays out of the public headers.
#ifndef densecorr_CgalSurfaceMesh_h
#define densecorr_CgalSurfaceMesh_h

#include "densecorr/Mesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <string>

namespace densecorr
{
using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalSurfaceMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

/// The mesh with its points and triangles in their order: vertex i is point
/// i, face f triangle f. `what` names the caller in the error thrown when a
/// triangle makes the mesh non-manifold or misoriented.
inline CgalSurfaceMesh toSurfaceMesh(const TriangleMesh& mesh, const std::string& what)
{
  CgalSurfaceMesh surface;
  surface.reserve(mesh.vertexCount(), 3 * mesh.triangleCount(), mesh.triangleCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    surface.add_vertex(
      CgalKernel::Point_3(mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2)));
  }
  using Vertex = CgalSurfaceMesh::Vertex_index;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const auto face = surface.add_face(
      Vertex(mesh.triangles(f, 0)), Vertex(mesh.triangles(f, 1)), Vertex(mesh.triangles(f, 2)));
    if (face == CgalSurfaceMesh::null_face())
    {
      throw Error(what + ": triangle " + std::to_string(f) +
        " makes the mesh non-manifold or misoriented; check it with MeshValidation");
    }
  }
  return surface;
}
} // namespace densecorr

#endif
