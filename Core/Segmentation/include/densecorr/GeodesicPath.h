// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_GeodesicPath_h
#define densecorr_GeodesicPath_h

#include "densecorr/HalfedgeTopology.h"
#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace densecorr
{

/// A point of a path: a mesh vertex (vertex >= 0), or a point strictly inside
/// edge (edgeTail, edgeHead) at (1-t)*tail + t*head, with t in
/// [snapTolerance, 1 - snapTolerance] (see GeodesicPathOptions).
///
/// As a SurfacePoint, a vertex is on one of its triangles, and an edge point
/// on the triangle left of the edge from edgeTail to edgeHead, weights 1-t
/// and t at those corners, 0 at the third: position() and anything else that
/// takes a SurfacePoint takes a path point. What it adds is the edge: paths
/// are joined across triangles and along edges, and cut by splitting edges
/// at t, which a triangle and its weights do not name (an edge point lies on
/// two triangles, and a zero weight does not say which edge of which).
struct PathPoint : SurfacePoint
{
  int edgeTail = -1;
  int edgeHead = -1;
  double t = 0.0;
};

enum class GeodesicMethod
{
  /// The shortest path along mesh edges: every point is a vertex.
  EdgeDijkstra,
  /// A locally shortest path that crosses faces (Xin & Wang 2007, "Efficiently
  /// determining a locally exact shortest path on polyhedral surfaces"): a
  /// short path through points inside the edges (see steinerPoints) gives a
  /// strip of triangles; the shortest path inside the unfolded strip (funnel
  /// algorithm) is taken, and the strip moved to the other side of each
  /// vertex where the path bends but the other side is flatter than a
  /// straight line, until none is. It may pass through saddle and boundary
  /// vertices. Never longer than EdgeDijkstra; typically within 0.5% of the
  /// exact geodesic on real meshes (a locally shortest path can be a longer
  /// one than the exact geodesic, wrapped differently round saddle vertices).
  Smooth
};

/// A polyline on the mesh from the first point (vertex `from`) to the last
/// (vertex `to`). Consecutive points lie in one common triangle:
/// either they are on its boundary but not on a common edge (the segment
/// crosses the triangle), or they are on one edge (the segment runs along it).
/// No two consecutive points are equal.
struct GeodesicPath
{
  std::vector<PathPoint> points;
  /// 3-D length of the polyline.
  double length = 0.0;
  /// Smooth: straightening passes run (each one unfolds the strip and pulls
  /// the path taut); EdgeDijkstra: 0.
  int iterations = 0;
};

struct GeodesicPathOptions
{
  enum class Search
  {
    /// A* with the Euclidean distance to the goal as heuristic.
    AStar,
    /// Dijkstra, stopped when the goal is settled (for comparison).
    Dijkstra
  };
  /// How EdgeDijkstra searches the edge graph.
  Search search = Search::AStar;
  /// Smooth starts from a shortest path, found by A*, in the graph of the
  /// vertices and this many points inside each edge, joined across each
  /// triangle (#V + steinerPoints * #edges nodes, built on the fly). More
  /// points start it nearer the exact geodesic, so that straightening less
  /// often ends in another local minimum (wrapped round saddle vertices the
  /// exact path passes on their other side), at the cost of search time: 3
  /// makes Smooth about 10 times slower than EdgeDijkstra, 0 (start from the
  /// edge path) about 2 times.
  int steinerPoints = 3;
  /// A crossing closer to an edge end than this fraction of the edge's length
  /// becomes that vertex, so that cutting along the path makes no needle
  /// triangles. Snapping moves a Smooth path off its straight line by at most
  /// this fraction of an edge; 0 snaps only exact hits.
  double snapTolerance = 1e-3;
  /// Cap on Smooth's straightening passes. Each pass after the first moves
  /// the strip across every vertex where the path can be shortened, so real
  /// paths need few; a capped path is still never longer than the edge path,
  /// only maybe not locally shortest.
  int maxIterations = 200;
};

/// Shortest paths between vertices of one mesh. Builds the edge graph once,
/// then answers many queries; find() is const and thread-safe. Degenerate
/// triangles are tolerated (Smooth then keeps its start path where
/// straightening fails).
class GeodesicPathFinder
{
public:
  /// mesh: #V by 3 points, #F by 3 triangles; topology: built from
  /// mesh.triangles and mesh.vertexCount(). Both are copied. Throws
  /// densecorr::Error when an option is out of range.
  GeodesicPathFinder(const TriangleMesh& mesh, const HalfedgeTopology& topology,
    const GeodesicPathOptions& options = {});
  ~GeodesicPathFinder();
  GeodesicPathFinder(GeodesicPathFinder&&) noexcept;
  GeodesicPathFinder& operator=(GeodesicPathFinder&&) noexcept;

  /// Shortest path from vertex `from` to vertex `to` (equal: a one-point path
  /// of length 0). Throws densecorr::Error naming both vertices when either is
  /// out of range or they are not connected.
  GeodesicPath find(int from, int to, GeodesicMethod method = GeodesicMethod::Smooth) const;

  /// The shortest path from `from` to `to` that enters no triangle t with
  /// blockedTriangles[t] (#F flags): each of its segments lies in an
  /// unblocked triangle, so it meets blocked triangles at most on edges and
  /// corners they share with unblocked ones. Lets a later path keep clear of
  /// earlier ones. Throws densecorr::Error as find() does, also when the
  /// blocked triangles separate the two vertices or the flags are not #F.
  GeodesicPath findAvoiding(int from, int to, const std::vector<bool>& blockedTriangles,
    GeodesicMethod method = GeodesicMethod::Smooth) const;

  const GeodesicPathOptions& options() const;

private:
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

} // namespace densecorr

#endif
