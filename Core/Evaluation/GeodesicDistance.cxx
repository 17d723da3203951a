// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/GeodesicDistance.h"

#include "densecorr/ClosestPoint.h"
#include "densecorr/HalfedgeTopology.h"

#include "Common/CgalSurfaceMesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace densecorr
{

namespace
{
using Kernel = CgalKernel;
using CgalMesh = CgalSurfaceMesh;
using VertexIndex = CgalMesh::Vertex_index;
using FaceIndex = CgalMesh::Face_index;
using ShortestPaths =
  CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, CgalMesh>>;
using HeatMethod = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<CgalMesh,
  CGAL::Heat_method_3::Intrinsic_Delaunay>;

constexpr double infinity = std::numeric_limits<double>::infinity();

bool sharesTriangle(const TriangleMesh& mesh, const SurfacePoint& a, const SurfacePoint& b)
{
  if (a.triangle == b.triangle)
  {
    return true;
  }
  const auto corner = [&](const SurfacePoint& vertex, const SurfacePoint& other)
  {
    return vertex.isVertex() && (mesh.triangles.row(other.triangle).array() == vertex.vertex).any();
  };
  return corner(a, b) || corner(b, a);
}
/// A point on face `face` of `cgal` in CGAL's terms: weights in the order of
/// the sources of the face's halfedges from halfedge(face), which is how
/// Surface_mesh_shortest_path indexes them. corners: the face's vertices in
/// the order of `weights`.
ShortestPaths::Face_location cgalLocation(
  const CgalMesh& cgal, int face, const Eigen::Vector3i& corners, const Eigen::Vector3d& weights)
{
  ShortestPaths::Barycentric_coordinates w{0.0, 0.0, 0.0};
  auto h = cgal.halfedge(FaceIndex(face));
  for (int k = 0; k < 3; ++k, h = cgal.next(h))
  {
    for (int corner = 0; corner < 3; ++corner)
    {
      if (corners[corner] == static_cast<int>(cgal.source(h)))
      {
        w[k] = weights[corner];
      }
    }
  }
  return {FaceIndex(face), w};
}

/// CGAL 5.5's exact geodesics are wrong from a source on an edge with
/// unequal weights (notes/BUILDING.md); a nudge of 1e-9 into the face is not.
ShortestPaths::Face_location nudged(ShortestPaths::Face_location location)
{
  auto& weights = location.second;
  if (weights[0] == 0.0 || weights[1] == 0.0 || weights[2] == 0.0)
  {
    constexpr double nudge = 1e-9;
    for (auto& w : weights)
    {
      w = (1.0 - 3.0 * nudge) * w + nudge;
    }
  }
  return location;
}

/// The length of a surface path from a to b through mesh vertices: straight
/// to a corner of a's triangle, along edges (Dijkstra, stopped once no
/// shorter path can be found), straight from a corner of b's triangle. An
/// upper bound on their geodesic distance; infinite when not connected.
double edgePathLength(const TriangleMesh& mesh, const HalfedgeTopology& topology,
  const SurfacePoint& a, const SurfacePoint& b)
{
  const Eigen::Vector3d pa = position(mesh, a);
  const Eigen::Vector3d pb = position(mesh, b);
  std::unordered_map<int, double> distance;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int k = 0; k < 3; ++k)
  {
    const int v = mesh.triangles(a.triangle, k);
    const double d = (mesh.points.row(v).transpose() - pa).norm();
    if (!distance.count(v) || d < distance[v])
    {
      distance[v] = d;
      queue.push({d, v});
    }
  }
  std::array<double, 3> toB;
  for (int k = 0; k < 3; ++k)
  {
    toB[k] = (mesh.points.row(mesh.triangles(b.triangle, k)).transpose() - pb).norm();
  }
  double best = infinity;
  while (!queue.empty() && queue.top().first < best)
  {
    // Not a structured binding: the lambda below uses d and v, and capturing
    // structured bindings is C++20 (clang refuses it in C++17).
    const double d = queue.top().first;
    const int v = queue.top().second;
    queue.pop();
    if (d > distance[v])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.triangles(b.triangle, k) == v)
      {
        best = std::min(best, d + toB[k]);
      }
    }
    topology.forEachOutgoing(v,
      [&](int h)
      {
        for (const int w : {topology.head(h), topology.oppositeVertex(h)})
        {
          const double dw = d + (mesh.points.row(w) - mesh.points.row(v)).norm();
          const auto found = distance.find(w);
          if (found == distance.end() || dw < found->second)
          {
            distance[w] = dw;
            queue.push({dw, w});
          }
        }
      });
  }
  return best;
}

/// The triangles a geodesic from a of length at most `radius` can cross:
/// every point of it is within `radius` of a in space, so it stays in the
/// edge-connected triangles that meet that ball, grown from a's triangle.
std::vector<int> trianglesNear(
  const TriangleMesh& mesh, const HalfedgeTopology& topology, const SurfacePoint& a, double radius)
{
  const Eigen::Vector3d pa = position(mesh, a);
  std::vector<int> patch{a.triangle};
  std::unordered_map<int, bool> seen{{a.triangle, true}};
  for (std::size_t i = 0; i < patch.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int twin = topology.opposite(HalfedgeTopology::halfedge(patch[i], k));
      const int f = twin < 0 ? -1 : HalfedgeTopology::face(twin);
      if (f < 0 || seen.count(f))
      {
        continue;
      }
      const auto corner = [&](int c)
      { return Eigen::Vector3d(mesh.points.row(mesh.triangles(f, c)).transpose()); };
      const bool near =
        (closestPointOnTriangle(pa, corner(0), corner(1), corner(2)) - pa).norm() <= radius;
      seen[f] = near;
      if (near)
      {
        patch.push_back(f);
      }
    }
  }
  return patch;
}

/// `faces` of mesh as a CGAL mesh. A vertex whose triangles in `faces` form
/// several fans (separated by triangles left out) gets one copy per fan, so
/// that the patch is a manifold CGAL accepts. Returns the new corners of
/// each face, in the order of `faces`.
Triangles patchMesh(const TriangleMesh& mesh, const HalfedgeTopology& topology,
  const std::vector<int>& faces, CgalMesh& cgal)
{
  std::unordered_map<int, int> index;
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    index[faces[i]] = static_cast<int>(i);
  }
  Triangles corners = Triangles::Constant(static_cast<Eigen::Index>(faces.size()), 3, -1);
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (corners(i, k) >= 0)
      {
        continue;
      }
      // A new copy of this corner's vertex for the whole fan of patch
      // triangles reached by rotating across shared edges, both ways.
      const int v = mesh.triangles(faces[i], k);
      const int copy = static_cast<int>(
        cgal.add_vertex(Kernel::Point_3(mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2))));
      const int start = HalfedgeTopology::halfedge(faces[i], k);
      for (const bool forward : {true, false})
      {
        int h = start;
        while (h >= 0)
        {
          const auto found = index.find(HalfedgeTopology::face(h));
          if (found == index.end())
          {
            break;
          }
          corners(found->second, h % 3) = copy;
          h = forward
            ? topology.nextOutgoing(h)
            : (topology.opposite(h) < 0 ? -1 : HalfedgeTopology::next(topology.opposite(h)));
          if (h == start)
          {
            break;
          }
        }
      }
    }
  }
  for (Eigen::Index i = 0; i < corners.rows(); ++i)
  {
    cgal.add_face(
      VertexIndex(corners(i, 0)), VertexIndex(corners(i, 1)), VertexIndex(corners(i, 2)));
  }
  return corners;
}
} // namespace

struct SurfaceGeodesics::Impl
{
  TriangleMesh mesh;
  HalfedgeTopology topology;
  /// Mutable: the heat method works in a property map it adds to the mesh
  /// (and removes again), so concurrent queries are not safe.
  mutable CgalMesh cgal;

  void checkPoint(const SurfacePoint& p, const char* what) const
  {
    if (p.isVertex() ? p.vertex >= mesh.vertexCount()
                     : p.triangle < 0 || p.triangle >= mesh.triangleCount())
    {
      throw Error(std::string("geodesic distances: the ") + what + " is not on the mesh");
    }
  }

  /// The loops over the vertices report every this many.
  static constexpr int reportEvery = 8192;

  Eigen::VectorXd exactDistances(
    const SurfacePoint& seed, const std::function<void(double)>& progress) const
  {
    Eigen::VectorXd distance = Eigen::VectorXd::Constant(mesh.vertexCount(), infinity);
    ShortestPaths paths(cgal);
    if (seed.isVertex())
    {
      paths.add_source_point(VertexIndex(seed.vertex));
    }
    else
    {
      paths.add_source_point(nudged(cgalLocation(
        cgal, seed.triangle, mesh.triangles.row(seed.triangle).transpose(), seed.barycentric)));
    }
    progress(0.05);
    paths.build_sequence_tree();
    progress(0.8);
    for (const VertexIndex v : cgal.vertices())
    {
      if (static_cast<int>(v) % reportEvery == 0)
      {
        progress(0.8 + 0.15 * static_cast<int>(v) / distance.size());
      }
      if (!cgal.is_isolated(v))
      {
        distance[static_cast<int>(v)] = paths.shortest_distance_to_source_points(v).first;
      }
    }
    return distance;
  }

  Eigen::VectorXd heatDistances(
    const SurfacePoint& seed, const std::function<void(double)>& progress) const
  {
    Eigen::VectorXd distance = Eigen::VectorXd::Constant(mesh.vertexCount(), infinity);
    // The heat method starts from vertices: a face seed starts from its
    // heaviest corner.
    int corner = seed.vertex;
    if (!seed.isVertex())
    {
      Eigen::Index k = 0;
      seed.barycentric.maxCoeff(&k);
      corner = mesh.triangles(seed.triangle, static_cast<int>(k));
    }
    // The property map is removed however this ends (a cancel included), so
    // that the mesh is left as it was.
    struct ScopedMap
    {
      CgalMesh& mesh;
      CgalMesh::Property_map<VertexIndex, double> map;
      ~ScopedMap() { mesh.remove_property_map(map); }
    } scoped{cgal, cgal.add_property_map<VertexIndex, double>("v:heat", 0.0).first};
    progress(0.05);
    {
      HeatMethod heat(cgal);
      progress(0.4);
      heat.add_source(VertexIndex(corner));
      heat.estimate_geodesic_distances(scoped.map);
    }
    progress(0.9);
    for (const VertexIndex v : cgal.vertices())
    {
      if (static_cast<int>(v) % reportEvery == 0)
      {
        progress(0.9 + 0.05 * static_cast<int>(v) / distance.size());
      }
      if (!cgal.is_isolated(v))
      {
        distance[static_cast<int>(v)] = scoped.map[v];
      }
    }
    return distance;
  }
};

SurfaceGeodesics::SurfaceGeodesics(const TriangleMesh& mesh)
  : impl_(std::make_unique<Impl>())
{
  impl_->mesh = mesh;
  impl_->cgal = toSurfaceMesh(mesh, "geodesic distances");
  impl_->topology = HalfedgeTopology(mesh.triangles, mesh.vertexCount());
}

SurfaceGeodesics::~SurfaceGeodesics() = default;
SurfaceGeodesics::SurfaceGeodesics(SurfaceGeodesics&&) noexcept = default;
SurfaceGeodesics& SurfaceGeodesics::operator=(SurfaceGeodesics&&) noexcept = default;

DistanceMethod SurfaceGeodesics::resolve(DistanceMethod method) const
{
  if (method != DistanceMethod::Automatic)
  {
    return method;
  }
  return impl_->mesh.triangleCount() <= exactTriangleLimit ? DistanceMethod::Exact
                                                           : DistanceMethod::Heat;
}

Eigen::VectorXd SurfaceGeodesics::distancesFrom(const SurfacePoint& seed, DistanceMethod method,
  const std::function<void(double)>& progress) const
{
  impl_->checkPoint(seed, "seed");
  const auto report = [&](double fraction)
  {
    if (progress)
    {
      progress(fraction);
    }
  };
  report(0.0);
  // Neither method tells unreachable vertices apart (the exact one gives -1,
  // the heat method the largest double), so those of other components are
  // set to infinity here.
  Eigen::VectorXd distance = surfaceDistances(seed, method, report);
  report(0.95);
  const HalfedgeTopology& topology = impl_->topology;
  const int seedEdge = seed.isVertex() ? topology.outgoing(seed.vertex) : 0;
  Indices component;
  if (seedEdge < 0 || topology.labelComponents(component) == 1)
  {
    report(1.0);
    return distance;
  }
  const int seedFace = seed.isVertex() ? HalfedgeTopology::face(seedEdge) : seed.triangle;
  Eigen::VectorXd reachable = Eigen::VectorXd::Constant(distance.size(), infinity);
  for (int f = 0; f < topology.faceCount(); ++f)
  {
    if (component[f] == component[seedFace])
    {
      for (int k = 0; k < 3; ++k)
      {
        reachable[topology.triangles()(f, k)] = distance[topology.triangles()(f, k)];
      }
    }
  }
  report(1.0);
  return reachable;
}

Eigen::VectorXd SurfaceGeodesics::surfaceDistances(const SurfacePoint& seed, DistanceMethod method,
  const std::function<void(double)>& progress) const
{
  return resolve(method) == DistanceMethod::Exact ? impl_->exactDistances(seed, progress)
                                                  : impl_->heatDistances(seed, progress);
}

double SurfaceGeodesics::exactDistance(const SurfacePoint& a, const SurfacePoint& b) const
{
  impl_->checkPoint(a, "first point");
  impl_->checkPoint(b, "second point");
  const TriangleMesh& mesh = impl_->mesh;
  if (sharesTriangle(mesh, a, b))
  {
    return (position(mesh, a) - position(mesh, b)).norm();
  }
  // Exact geodesics cost far more than linear time from a face point
  // (seconds on 15k triangles), so they run on the patch the geodesic can
  // reach: triangles within the length of an edge path in space.
  const double bound = edgePathLength(mesh, impl_->topology, a, b);
  if (!std::isfinite(bound))
  {
    return infinity;
  }
  // The margin keeps b's triangle in despite rounding in the bound.
  const std::vector<int> faces =
    trianglesNear(mesh, impl_->topology, a, bound * (1.0 + 1e-9) + 1e-12);
  const auto inPatch = std::find(faces.begin(), faces.end(), b.triangle);
  if (inPatch == faces.end())
  {
    throw Error("geodesic distances: the patch round the first point misses the second; "
                "the mesh has degenerate triangles?");
  }
  CgalMesh patch;
  const Triangles corners = patchMesh(mesh, impl_->topology, faces, patch);
  const auto local = [&](const SurfacePoint& p, int face)
  {
    Eigen::Vector3d weights = p.barycentric;
    if (p.isVertex())
    {
      for (int k = 0; k < 3; ++k)
      {
        weights[k] = mesh.triangles(faces[face], k) == p.vertex ? 1.0 : 0.0;
      }
    }
    return cgalLocation(patch, face, corners.row(face).transpose(), weights);
  };
  ShortestPaths paths(patch);
  paths.add_source_point(nudged(local(a, 0)));
  paths.build_sequence_tree();
  const double d =
    paths
      .shortest_distance_to_source_points(local(b, static_cast<int>(inPatch - faces.begin())).first,
        local(b, static_cast<int>(inPatch - faces.begin())).second)
      .first;
  return d < 0.0 ? bound : std::min(d, bound);
}

} // namespace densecorr
