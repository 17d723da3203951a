// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_GeodesicDistance_h
#define densecorr_GeodesicDistance_h

#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <functional>
#include <memory>

namespace densecorr
{

enum class DistanceMethod
{
  /// Exact polyhedral geodesics (CGAL's Surface_mesh_shortest_path, Xin &
  /// Wang): any seed on the surface; cost grows faster than #F (about 0.2 s
  /// for 10k triangles, 49 s for 100k, from one seed).
  Exact,
  /// CGAL's heat method on an intrinsic Delaunay triangulation: a vertex seed
  /// (a face seed uses its nearest corner); about 1 s for 100k triangles,
  /// within a few percent of exact away from the seed.
  Heat,
  /// Exact up to exactTriangleLimit triangles, heat beyond.
  Automatic
};

/// Up to this many triangles DistanceMethod::Automatic is exact.
constexpr int exactTriangleLimit = 20000;

/// Geodesic distances on one mesh. Builds CGAL's halfedge mesh once for many
/// queries. The mesh must be an oriented manifold (MeshValidation); points no
/// triangle uses, and those of other components than the seed's, get
/// infinite distances.
class SurfaceGeodesics
{
public:
  /// mesh: #V by 3 points, #F by 3 triangles (copied). Queries are const
  /// but not thread-safe (the heat method keeps scratch data on the mesh).
  explicit SurfaceGeodesics(const TriangleMesh& mesh);
  ~SurfaceGeodesics();
  SurfaceGeodesics(SurfaceGeodesics&&) noexcept;
  SurfaceGeodesics& operator=(SurfaceGeodesics&&) noexcept;

  /// #V distances from `seed` to every vertex. `progress`, when given, is
  /// called with the fraction done and may throw densecorr::Cancelled (see
  /// densecorr/Parallel.h, "Progress and cancelling"): before and after
  /// CGAL's computation and through the loops over the vertices; CGAL's
  /// sequence tree (Exact) and heat solve cannot be interrupted themselves.
  Eigen::VectorXd distancesFrom(const SurfacePoint& seed,
    DistanceMethod method = DistanceMethod::Automatic,
    const std::function<void(double)>& progress = {}) const;

  /// The exact geodesic distance between two points of the surface (infinite
  /// when they are on different components). Two points of one triangle are
  /// joined by their straight segment. Otherwise the exact search runs on the
  /// patch the geodesic can reach: the triangles, edge-connected to a's,
  /// within the length L of an edge path (Dijkstra) from a in space; its cost
  /// grows with L (about 17 ms for L ~ 0.007 sqrt(area) on 15k triangles,
  /// against about 5 s for a face point on the whole mesh).
  double exactDistance(const SurfacePoint& a, const SurfacePoint& b) const;

  /// The method `method` stands for on this mesh (Automatic resolved).
  DistanceMethod resolve(DistanceMethod method) const;

private:
  /// distancesFrom before the vertices out of reach are set to infinity.
  Eigen::VectorXd surfaceDistances(const SurfacePoint& seed, DistanceMethod method,
    const std::function<void(double)>& progress) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace densecorr

#endif
