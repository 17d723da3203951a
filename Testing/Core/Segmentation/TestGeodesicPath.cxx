// SPDX-License-Identifier: GPL-3.0-or-later
#include "DenseCorrTestData.h"
#include "densecorr/GeodesicPath.h"
#include "densecorr/Geometry.h"

// CGAL's exact geodesics are the reference. Simple_cartesian: this program is
// not built with -frounding-math, which CGAL's filtered kernels need.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace
{

using densecorr::GeodesicMethod;
using densecorr::GeodesicPath;
using densecorr::GeodesicPathFinder;
using densecorr::GeodesicPathOptions;
using densecorr::HalfedgeTopology;
using densecorr::PathPoint;
using densecorr::TriangleMesh;

using Kernel = CGAL::Simple_cartesian<double>;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using ShortestPaths =
  CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<Kernel, CgalMesh>>;

using densecorr::pi;

/// Exact geodesic distances (Chen & Han, by CGAL) from `source` to `targets`.
std::vector<double> exactDistances(
  const TriangleMesh& mesh, int source, const std::vector<int>& targets)
{
  CgalMesh cgal;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    cgal.add_vertex(Kernel::Point_3(mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2)));
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    cgal.add_face(CgalMesh::Vertex_index(mesh.triangles(f, 0)),
      CgalMesh::Vertex_index(mesh.triangles(f, 1)), CgalMesh::Vertex_index(mesh.triangles(f, 2)));
  }
  ShortestPaths paths(cgal);
  paths.add_source_point(CgalMesh::Vertex_index(source));
  paths.build_sequence_tree();
  std::vector<double> distances;
  for (const int t : targets)
  {
    distances.push_back(paths.shortest_distance_to_source_points(CgalMesh::Vertex_index(t)).first);
  }
  return distances;
}

/// Triangles with vertex v, or with both ends of p's edge.
std::set<int> trianglesAt(const TriangleMesh& mesh, const PathPoint& p)
{
  std::set<int> faces;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const auto has = [&](int v)
    { return mesh.triangles(f, 0) == v || mesh.triangles(f, 1) == v || mesh.triangles(f, 2) == v; };
    if (p.isVertex() ? has(p.vertex) : has(p.edgeTail) && has(p.edgeHead))
    {
      faces.insert(f);
    }
  }
  return faces;
}

/// The contract the path cutter relies on.
void expectValidPath(const TriangleMesh& mesh, const HalfedgeTopology& topology,
  const GeodesicPath& path, int from, int to, double snapTolerance)
{
  ASSERT_GE(path.points.size(), 2u);
  EXPECT_EQ(path.points.front().vertex, from);
  EXPECT_EQ(path.points.back().vertex, to);
  double length = 0.0;
  for (std::size_t i = 0; i < path.points.size(); ++i)
  {
    const PathPoint& p = path.points[i];
    if (!p.isVertex())
    {
      EXPECT_TRUE(topology.findHalfedge(p.edgeTail, p.edgeHead) >= 0 ||
        topology.findHalfedge(p.edgeHead, p.edgeTail) >= 0)
        << "point " << i << " is on (" << p.edgeTail << ", " << p.edgeHead << "), not an edge";
      EXPECT_GE(p.t, snapTolerance) << "point " << i << " should have snapped to its tail";
      EXPECT_LE(p.t, 1.0 - snapTolerance) << "point " << i << " should have snapped to its head";
    }
    if (i == 0)
    {
      continue;
    }
    const PathPoint& q = path.points[i - 1];
    const bool same = p.isVertex()
      ? q.vertex == p.vertex
      : !q.isVertex() && q.edgeTail == p.edgeTail && q.edgeHead == p.edgeHead && q.t == p.t;
    EXPECT_FALSE(same) << "points " << i - 1 << " and " << i << " are equal";
    std::vector<int> common;
    const std::set<int> a = trianglesAt(mesh, q);
    const std::set<int> b = trianglesAt(mesh, p);
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
    EXPECT_FALSE(common.empty()) << "points " << i - 1 << " and " << i << " share no triangle";
    length += (position(mesh, p) - position(mesh, q)).norm();
  }
  EXPECT_NEAR(path.length, length, 1e-12 * length);
}

/// The angles on either side of the path at its point i, a vertex inside the
/// mesh: measured round the fan of triangles from the point before to the
/// point after, one way and the other.
std::pair<double, double> sideAngles(
  const TriangleMesh& mesh, const HalfedgeTopology& topology, const GeodesicPath& path, int i)
{
  const int w = path.points[i].vertex;
  const Eigen::Vector3d at = mesh.points.row(w).transpose();
  const auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  { return std::atan2(a.cross(b).norm(), a.dot(b)); };
  // Polar angles round w of both neighbours, from the first outgoing edge.
  double total = 0.0;
  std::array<double, 2> polar{-1.0, -1.0};
  topology.forEachOutgoing(w,
    [&](int h)
    {
      const int face = HalfedgeTopology::face(h);
      const Eigen::Vector3d first = mesh.points.row(topology.head(h)).transpose() - at;
      const Eigen::Vector3d second =
        mesh.points.row(topology.tail(HalfedgeTopology::prev(h))).transpose() - at;
      for (int k = 0; k < 2; ++k)
      {
        const PathPoint& p = path.points[i + 2 * k - 1];
        if (polar[k] < 0.0 && trianglesAt(mesh, p).count(face))
        {
          polar[k] = total + angle(first, position(mesh, p) - at);
        }
      }
      total += angle(first, second);
    });
  const double oneWay = std::fmod(polar[1] - polar[0] + 2.0 * total, total);
  return {oneWay, total - oneWay};
}

/// An nx by ny grid of unit squares in the plane z = 0, split along
/// alternating diagonals; each vertex moved by up to `jitter` in x and y.
TriangleMesh grid(int nx, int ny, double jitter)
{
  TriangleMesh mesh;
  mesh.points.resize((nx + 1) * (ny + 1), 3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  for (int j = 0; j <= ny; ++j)
  {
    for (int i = 0; i <= nx; ++i)
    {
      mesh.points.row(j * (nx + 1) + i) << i + offset(random), j + offset(random), 0.0;
    }
  }
  mesh.triangles.resize(2 * nx * ny, 3);
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const int a = j * (nx + 1) + i;
      const int b = a + 1;
      const int c = a + nx + 2;
      const int d = a + nx + 1;
      const int f = 2 * (j * nx + i);
      if ((i + j) % 2 == 0)
      {
        mesh.triangles.row(f) << a, b, c;
        mesh.triangles.row(f + 1) << a, c, d;
      }
      else
      {
        mesh.triangles.row(f) << a, b, d;
        mesh.triangles.row(f + 1) << b, c, d;
      }
    }
  }
  return mesh;
}

/// The triangles of `mesh` for which keep(centroid) holds, all points kept.
template <typename Keep>
TriangleMesh keepTriangles(const TriangleMesh& mesh, Keep keep)
{
  std::vector<int> kept;
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      centroid += mesh.points.row(mesh.triangles(f, k)).transpose() / 3.0;
    }
    if (keep(centroid))
    {
      kept.push_back(f);
    }
  }
  TriangleMesh result{mesh.points, densecorr::Triangles(kept.size(), 3)};
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    result.triangles.row(i) = mesh.triangles.row(kept[i]);
  }
  return result;
}

/// A closed prism round the z axis: `sides` sides of a unit circle, rings at
/// z = -2..2, capped by fans to the centres of the end polygons.
TriangleMesh closedCylinder(int sides)
{
  constexpr int rings = 5;
  TriangleMesh mesh;
  mesh.points.resize(rings * sides + 2, 3);
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const double angle = 2.0 * pi * s / sides;
      mesh.points.row(r * sides + s) << std::cos(angle), std::sin(angle), r - 2.0;
    }
  }
  const int bottom = rings * sides;
  const int top = bottom + 1;
  mesh.points.row(bottom) << 0.0, 0.0, -2.0;
  mesh.points.row(top) << 0.0, 0.0, 2.0;
  std::vector<Eigen::Vector3i> triangles;
  for (int r = 0; r + 1 < rings; ++r)
  {
    for (int s = 0; s < sides; ++s)
    {
      const int a = r * sides + s;
      const int b = r * sides + (s + 1) % sides;
      triangles.emplace_back(a, b, b + sides);
      triangles.emplace_back(a, b + sides, a + sides);
    }
  }
  for (int s = 0; s < sides; ++s)
  {
    const int next = (s + 1) % sides;
    triangles.emplace_back(bottom, next, s);
    triangles.emplace_back(top, (rings - 1) * sides + s, (rings - 1) * sides + next);
  }
  mesh.triangles.resize(static_cast<int>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.triangles.row(f) = triangles[f].transpose();
  }
  return mesh;
}

int vertexAt(const TriangleMesh& mesh, const Eigen::Vector3d& x)
{
  Eigen::Index nearest = 0;
  (mesh.points.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  return static_cast<int>(nearest);
}

double distance(const TriangleMesh& mesh, int a, int b)
{
  return (mesh.points.row(a) - mesh.points.row(b)).norm();
}

} // namespace

TEST(GeodesicPath, SmoothIsWithinOnePercentOfExactGeodesicsOnCGALMeshes)
{
  for (const std::string name : {"sphere", "hand", "cow", "bull"})
  {
    const TriangleMesh mesh = densecorr::testing::cgalMesh(name);
    const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
    const GeodesicPathFinder finder(mesh, topology);
    std::mt19937 random(42);
    std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
    for (int s = 0; s < 2; ++s)
    {
      const int source = vertex(random);
      std::vector<int> targets(4);
      std::generate(targets.begin(), targets.end(), [&] { return vertex(random); });
      const std::vector<double> exact = exactDistances(mesh, source, targets);
      for (std::size_t k = 0; k < targets.size(); ++k)
      {
        SCOPED_TRACE(name + ": vertex " + std::to_string(source) + " to " +
          std::to_string(targets[k]) + ", exact " + std::to_string(exact[k]));
        const GeodesicPath smooth = finder.find(source, targets[k]);
        const GeodesicPath edges = finder.find(source, targets[k], GeodesicMethod::EdgeDijkstra);
        expectValidPath(mesh, topology, smooth, source, targets[k], 1e-3);
        // A path on the surface is never shorter than the exact geodesic.
        EXPECT_GE(smooth.length, exact[k] * (1.0 - 1e-9));
        EXPECT_LE(smooth.length, exact[k] * 1.01);
        EXPECT_LE(smooth.length, edges.length);
        EXPECT_LT(smooth.iterations, finder.options().maxIterations);
      }
    }
  }
}

TEST(GeodesicPath, IsLocallyShortest)
{
  // Without snapping, Smooth's path passes a vertex inside the mesh only
  // where neither side is flatter than a straight line: going round it
  // either way would be longer.
  GeodesicPathOptions options;
  options.snapTolerance = 0.0;
  int checked = 0;
  for (const std::string name : {"bull", "cow", "elephant-with-holes"})
  {
    const TriangleMesh mesh = densecorr::testing::cgalMesh(name);
    const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
    const GeodesicPathFinder finder(mesh, topology, options);
    std::mt19937 random(8);
    std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
    for (int k = 0; k < 10; ++k)
    {
      const int from = vertex(random);
      const int to = vertex(random);
      const GeodesicPath path = finder.find(from, to);
      for (std::size_t i = 1; i + 1 < path.points.size(); ++i)
      {
        const int w = path.points[i].vertex;
        if (w >= 0 && !topology.isBoundaryVertex(w))
        {
          const auto [one, other] = sideAngles(mesh, topology, path, static_cast<int>(i));
          EXPECT_GE(std::min(one, other), pi - 1e-6)
            << name << ": vertex " << from << " to " << to << " passes vertex " << w;
          ++checked;
        }
      }
    }
  }
  // Paths on scanned meshes do pass saddle vertices.
  EXPECT_GT(checked, 10);
}

TEST(GeodesicPath, SatisfiesTheCutterContractOnOpenAndClosedMeshes)
{
  GeodesicPathOptions fromEdges;
  fromEdges.steinerPoints = 0;
  for (const auto& [name, options] :
    {std::pair{"elephant", GeodesicPathOptions{}}, std::pair{"cylinder", GeodesicPathOptions{}},
      std::pair{"hand", GeodesicPathOptions{}}, std::pair{"hand", fromEdges}})
  {
    const TriangleMesh mesh = densecorr::testing::cgalMesh(name);
    const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
    const GeodesicPathFinder finder(mesh, topology, options);
    std::mt19937 random(3);
    std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
    for (int k = 0; k < 10; ++k)
    {
      const int from = vertex(random);
      const int to = vertex(random);
      SCOPED_TRACE(std::string(name) + ": vertex " + std::to_string(from) + " to " +
        std::to_string(to) + ", " + std::to_string(options.steinerPoints) + " Steiner points");
      const double edges = finder.find(from, to, GeodesicMethod::EdgeDijkstra).length;
      EXPECT_LE(finder.find(from, to).length, edges);
      for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
      {
        const GeodesicPath path = finder.find(from, to, method);
        expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
        EXPECT_GE(path.length, distance(mesh, from, to) * (1.0 - 1e-12));
      }
    }
  }
}

TEST(GeodesicPath, EdgeDijkstraIsAnEdgePathAndAStarAgreesWithDijkstra)
{
  const TriangleMesh mesh = densecorr::testing::cgalMesh("bull");
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder aStar(mesh, topology);
  GeodesicPathOptions options;
  options.search = GeodesicPathOptions::Search::Dijkstra;
  const GeodesicPathFinder dijkstra(mesh, topology, options);
  std::mt19937 random(5);
  std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
  for (int k = 0; k < 10; ++k)
  {
    const int from = vertex(random);
    const int to = vertex(random);
    const GeodesicPath path = aStar.find(from, to, GeodesicMethod::EdgeDijkstra);
    expectValidPath(mesh, topology, path, from, to, 0.0);
    EXPECT_EQ(path.iterations, 0);
    for (const PathPoint& p : path.points)
    {
      EXPECT_TRUE(p.isVertex());
    }
    const double reference = dijkstra.find(from, to, GeodesicMethod::EdgeDijkstra).length;
    EXPECT_NEAR(path.length, reference, 1e-12 * reference);
  }
}

TEST(GeodesicPath, IsTheStraightSegmentOnAPlanarGrid)
{
  // The segment (0,0)-(17,10) of the regular grid keeps away from all other
  // vertices, so nothing snaps and the path is exactly straight.
  const TriangleMesh mesh = grid(20, 12, 0.0);
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  const int from = vertexAt(mesh, {0.0, 0.0, 0.0});
  const int to = vertexAt(mesh, {17.0, 10.0, 0.0});
  const GeodesicPath path = finder.find(from, to);
  expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
  const double straight = distance(mesh, from, to);
  EXPECT_NEAR(path.length, straight, 1e-9 * straight);
  EXPECT_LT(path.length, finder.find(from, to, GeodesicMethod::EdgeDijkstra).length);
  const Eigen::Vector3d direction = (mesh.points.row(to) - mesh.points.row(from)).normalized();
  for (const PathPoint& p : path.points)
  {
    const Eigen::Vector3d offset = position(mesh, p) - mesh.points.row(from).transpose();
    EXPECT_NEAR(offset.cross(direction).norm(), 0.0, 1e-9);
  }
}

TEST(GeodesicPath, IsTheStraightSegmentOnAJitteredPlanarMesh)
{
  // Without snapping the straightened path is the segment itself, however
  // irregular the triangles it crosses.
  const TriangleMesh mesh = grid(30, 20, 0.3);
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  GeodesicPathOptions options;
  options.snapTolerance = 0.0;
  const GeodesicPathFinder finder(mesh, topology, options);
  for (const auto& [a, b] : {std::pair{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(30, 20, 0)},
         std::pair{Eigen::Vector3d(30, 0, 0), Eigen::Vector3d(1, 19, 0)},
         std::pair{Eigen::Vector3d(4, 18, 0), Eigen::Vector3d(25, 3, 0)}})
  {
    const int from = vertexAt(mesh, a);
    const int to = vertexAt(mesh, b);
    const GeodesicPath path = finder.find(from, to);
    expectValidPath(mesh, topology, path, from, to, 0.0);
    const double straight = distance(mesh, from, to);
    EXPECT_NEAR(path.length, straight, 1e-9 * straight);
  }
}

TEST(GeodesicPath, BendsAtTheReflexCornerOfAnLShapedDomain)
{
  // Boundary vertices cannot be passed on their outer side: the shortest path
  // round the corner (10, 10) of the L is two segments.
  const TriangleMesh mesh = keepTriangles(
    grid(20, 20, 0.0), [](const Eigen::Vector3d& c) { return c.x() < 10.0 || c.y() < 10.0; });
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  const int from = vertexAt(mesh, {19.0, 3.0, 0.0});
  const int to = vertexAt(mesh, {3.0, 19.0, 0.0});
  const int corner = vertexAt(mesh, {10.0, 10.0, 0.0});
  const GeodesicPath path = finder.find(from, to);
  expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
  const double expected = distance(mesh, from, corner) + distance(mesh, corner, to);
  EXPECT_NEAR(path.length, expected, 1e-9 * expected);
  EXPECT_TRUE(std::any_of(path.points.begin(), path.points.end(),
    [&](const PathPoint& p) { return p.vertex == corner; }));
}

TEST(GeodesicPath, GoesHalfWayRoundAClosedCylinder)
{
  // Unrolled, the side is flat: from (angle 0, z -1) to (angle pi, z 1) the
  // geodesic is the diagonal of a half perimeter by 2 rectangle.
  constexpr int sides = 32;
  const TriangleMesh mesh = closedCylinder(sides);
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  const int from = 1 * sides;
  const int to = 3 * sides + sides / 2;
  const GeodesicPath path = finder.find(from, to);
  expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
  const double halfPerimeter = sides * std::sin(pi / sides);
  const double expected = std::hypot(halfPerimeter, 2.0);
  EXPECT_NEAR(path.length, expected, 1e-9 * expected);
  EXPECT_NEAR(exactDistances(mesh, from, {to}).front(), expected, 1e-9 * expected);
}

TEST(GeodesicPath, JoinsAntipodalPointsOfASphere)
{
  const TriangleMesh mesh = densecorr::testing::cgalMesh("sphere");
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  Eigen::Index top = 0;
  Eigen::Index bottom = 0;
  mesh.points.col(2).maxCoeff(&top);
  mesh.points.col(2).minCoeff(&bottom);
  const int from = static_cast<int>(top);
  const int to = static_cast<int>(bottom);
  const GeodesicPath path = finder.find(from, to);
  expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
  const double exact = exactDistances(mesh, from, {to}).front();
  EXPECT_GE(path.length, exact * (1.0 - 1e-9));
  EXPECT_LE(path.length, exact * 1.01);
}

TEST(GeodesicPath, ReportsDisconnectedAndInvalidVertices)
{
  // Two tetrahedra, vertices 0-3 and 4-7.
  TriangleMesh mesh;
  mesh.points.resize(8, 3);
  mesh.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 5, 0, 0, 6, 0, 0, 5, 1, 0, 5, 0, 1;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2, 4, 6, 5, 4, 5, 7, 5, 6, 7, 4, 7, 6;
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    try
    {
      finder.find(1, 6, method);
      ADD_FAILURE() << "no error for vertices in different components";
    }
    catch (const densecorr::Error& error)
    {
      const std::string message = error.what();
      EXPECT_NE(message.find("vertex 1"), std::string::npos) << message;
      EXPECT_NE(message.find("vertex 6"), std::string::npos) << message;
    }
    EXPECT_THROW(finder.find(0, 8, method), densecorr::Error);
    EXPECT_THROW(finder.find(-1, 2, method), densecorr::Error);
  }
  const GeodesicPath same = finder.find(2, 2);
  ASSERT_EQ(same.points.size(), 1u);
  EXPECT_EQ(same.points.front().vertex, 2);
  EXPECT_EQ(same.length, 0.0);
  const GeodesicPath across = finder.find(1, 3);
  EXPECT_NEAR(across.length, std::sqrt(2.0), 1e-15);
}

TEST(GeodesicPath, AvoidingBlockedTrianglesGoesRoundThemAndNeverThrough)
{
  // A wall of blocked triangles, x in [10, 11] and y below `height`: the
  // path from (5, 5) to (15, 5) may run along its edges, so the shortest way
  // round is over its top edge, bending at both of its corners.
  const TriangleMesh mesh = grid(20, 20, 0.0);
  const HalfedgeTopology topology(mesh.triangles, mesh.vertexCount());
  const GeodesicPathFinder finder(mesh, topology);
  const auto wall = [&](double height)
  {
    std::vector<bool> blocked(mesh.triangleCount(), false);
    for (int f = 0; f < mesh.triangleCount(); ++f)
    {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (int k = 0; k < 3; ++k)
      {
        centroid += mesh.points.row(mesh.triangles(f, k)).transpose() / 3.0;
      }
      blocked[f] = centroid.x() > 10.0 && centroid.x() < 11.0 && centroid.y() < height;
    }
    return blocked;
  };
  const int from = vertexAt(mesh, {5.0, 5.0, 0.0});
  const int to = vertexAt(mesh, {15.0, 5.0, 0.0});
  const int left = vertexAt(mesh, {10.0, 15.0, 0.0});
  const int right = vertexAt(mesh, {11.0, 15.0, 0.0});
  const std::vector<bool> blocked = wall(15.0);
  const double over = distance(mesh, from, left) + 1.0 + distance(mesh, right, to);
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    const GeodesicPath path = finder.findAvoiding(from, to, blocked, method);
    expectValidPath(mesh, topology, path, from, to, finder.options().snapTolerance);
    for (std::size_t i = 1; i < path.points.size(); ++i)
    {
      const std::set<int> a = trianglesAt(mesh, path.points[i - 1]);
      const std::set<int> b = trianglesAt(mesh, path.points[i]);
      EXPECT_TRUE(std::any_of(a.begin(), a.end(), [&](int f) { return b.count(f) && !blocked[f]; }))
        << "segment " << i << " lies in no unblocked triangle";
    }
    if (method == GeodesicMethod::Smooth)
    {
      EXPECT_NEAR(path.length, over, 1e-9 * over);
    }
    else
    {
      EXPECT_GE(path.length, over * (1.0 - 1e-12));
    }
  }
  // Nothing blocked: the geodesic itself.
  EXPECT_EQ(finder.findAvoiding(from, to, std::vector<bool>(mesh.triangleCount(), false)).length,
    finder.find(from, to).length);
  // A wall across the whole grid leaves no way.
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    try
    {
      finder.findAvoiding(from, to, wall(21.0), method);
      ADD_FAILURE() << "a path through a wall of blocked triangles";
    }
    catch (const densecorr::Error& error)
    {
      EXPECT_NE(std::string(error.what()).find("avoids the blocked triangles"), std::string::npos)
        << error.what();
    }
  }
  EXPECT_THROW(finder.findAvoiding(from, to, std::vector<bool>(3, false)), densecorr::Error);
}
