// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/HoleFilling.h"

#include "Common/CgalSurfaceMesh.h"

#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>

#include <algorithm>
#include <iterator>
#include <utility>

namespace densecorr
{

namespace
{
using Halfedge = CgalSurfaceMesh::Halfedge_index;

/// One border halfedge of each boundary loop with the loop's edge count and
/// 3-D length.
struct Loop
{
  Halfedge start;
  int edges = 0;
  double length = 0.0;
};

std::vector<Loop> boundaryLoops(const CgalSurfaceMesh& surface)
{
  std::vector<Loop> loops;
  std::vector<char> seen(surface.number_of_halfedges(), 0);
  for (const Halfedge h : surface.halfedges())
  {
    if (!surface.is_border(h) || seen[h.idx()])
    {
      continue;
    }
    Loop loop{h};
    Halfedge at = h;
    do
    {
      seen[at.idx()] = 1;
      ++loop.edges;
      loop.length += std::sqrt(CGAL::squared_distance(
        surface.point(surface.source(at)), surface.point(surface.target(at))));
      at = surface.next(at);
    } while (at != h);
    loops.push_back(loop);
  }
  return loops;
}
} // namespace

FilledHoles fillHoles(const TriangleMesh& mesh, bool keepLongest)
{
  CgalSurfaceMesh surface = toSurfaceMesh(mesh, "hole filling");
  std::vector<Loop> loops = boundaryLoops(surface);
  std::sort(
    loops.begin(), loops.end(), [](const Loop& a, const Loop& b) { return a.length > b.length; });
  FilledHoles result;
  result.inputPoints = mesh.vertexCount();
  result.inputTriangles = mesh.triangleCount();
  for (std::size_t l = keepLongest ? 1 : 0; l < loops.size(); ++l)
  {
    std::vector<CgalSurfaceMesh::Face_index> faces;
    std::vector<CgalSurfaceMesh::Vertex_index> vertices;
    CGAL::Polygon_mesh_processing::triangulate_refine_and_fair_hole(
      surface, loops[l].start, std::back_inserter(faces), std::back_inserter(vertices));
    if (faces.empty())
    {
      throw Error("hole filling: the hole of " + std::to_string(loops[l].edges) +
        " boundary edges could not be triangulated");
    }
    result.holeEdges.push_back(loops[l].edges);
  }

  // Hole filling only adds elements, so the input's keep their indices.
  result.mesh.points.resize(static_cast<Eigen::Index>(surface.number_of_vertices()), 3);
  for (const auto v : surface.vertices())
  {
    const auto& p = surface.point(v);
    result.mesh.points.row(v.idx()) << p.x(), p.y(), p.z();
  }
  result.mesh.triangles.resize(static_cast<Eigen::Index>(surface.number_of_faces()), 3);
  result.mesh.triangles.topRows(mesh.triangleCount()) = mesh.triangles;
  for (const auto f : surface.faces())
  {
    if (static_cast<int>(f.idx()) < mesh.triangleCount())
    {
      continue;
    }
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(surface.halfedge(f), surface))
    {
      result.mesh.triangles(f.idx(), k++) = static_cast<int>(v.idx());
    }
  }
  return result;
}

} // namespace densecorr
