// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/SuiteGenerator.h"

#include "SuiteMeshes.h"
#include "densecorr/ClosestPoint.h"
#include "densecorr/Geometry.h"
#include "densecorr/OFFReader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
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
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// mesh as a Surface_mesh, vertices and faces in the same order.
SurfaceMesh toSurfaceMesh(const TriangleMesh& mesh)
{
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> vertices;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    vertices.push_back(out.add_vertex({mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2)}));
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    if (out.add_face(vertices[mesh.triangles(f, 0)], vertices[mesh.triangles(f, 1)],
          vertices[mesh.triangles(f, 2)]) == SurfaceMesh::null_face())
    {
      throw Error("remeshing: triangle " + std::to_string(f) + " makes the surface non-manifold");
    }
  }
  return out;
}

/// The mesh with its vertices and faces in Surface_mesh order (no garbage).
TriangleMesh toTriangleMesh(const SurfaceMesh& mesh)
{
  TriangleMesh out;
  out.points.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (const auto v : mesh.vertices())
  {
    const auto& p = mesh.point(v);
    out.points.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.triangles.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  for (const auto f : mesh.faces())
  {
    int k = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      out.triangles(static_cast<Eigen::Index>(f.idx()), k++) = static_cast<int>(v.idx());
    }
  }
  return out;
}

/// An isotropic remeshing of surface aiming at `vertices` vertices: edges of
/// the length whose equilateral triangles, 2 per vertex on a closed mesh,
/// tile the surface's area.
TriangleMesh remeshed(const TriangleMesh& surface, int vertices)
{
  const double edge = std::sqrt(surfaceArea(surface) / (std::sqrt(3.0) / 2.0 * vertices));
  SurfaceMesh mesh = toSurfaceMesh(surface);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(
    faces(mesh), edge, mesh, CGAL::parameters::number_of_iterations(6));
  mesh.collect_garbage();
  return toTriangleMesh(mesh);
}
} // namespace

Remeshing remeshTwice(const TriangleMesh& surface, int sourceVertices, int targetVertices)
{
  return {remeshed(surface, sourceVertices), remeshed(surface, targetVertices)};
}

namespace
{

LandmarkLocation vertexLocation(int vertex)
{
  LandmarkLocation location;
  location.surface.vertex = vertex;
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
  const SpaceMap warp = [](const Eigen::Vector3d& p)
  {
    return Eigen::Vector3d(
      1.25 * p.x() + 0.2 * p.z() * p.z(), 0.8 * p.y(), p.z() * (1.0 + 0.25 * p.x()));
  };
  SuiteCase c =
    makeCase(source, target, torus, [&](double u, double v) { return warp(torus(u, v)); });
  c.deformation = warp;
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
/// A landmark's semantic place: the point of the shared surface closest to
/// `probe`, a point just beyond the tip or inside the hole it names.
struct Probe
{
  const char* name;
  Eigen::Vector3d probe;
};

int nearestVertex(const TriangleMesh& mesh, const Eigen::Vector3d& p)
{
  Eigen::Index nearest = 0;
  (mesh.points.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  return static_cast<int>(nearest);
}

MeshMap mapOf(const std::vector<SurfacePoint>& images, const TriangleMesh& other)
{
  MeshMap map;
  const auto count = static_cast<Eigen::Index>(images.size());
  map.triangle.resize(count);
  map.barycentric.resize(count, 3);
  map.point.resize(count, 3);
  for (Eigen::Index v = 0; v < count; ++v)
  {
    map.triangle[v] = images[v].triangle;
    map.barycentric.row(v) = images[v].barycentric.transpose();
    map.point.row(v) = position(other, images[v]).transpose();
  }
  return map;
}

/// Source landmarks at the source vertices nearest the probes' places on
/// `surface`, target ones at those vertices' true images (face locations,
/// so that landmarks correspond exactly); paths by landmark names.
LandmarkFile probedLandmarks(const SuiteCase& c, const TriangleMesh& surface,
  const std::vector<Probe>& probes, const std::vector<std::vector<const char*>>& paths)
{
  std::vector<Eigen::Vector3d> queries;
  for (const Probe& p : probes)
  {
    queries.push_back(p.probe);
  }
  const std::vector<SurfacePoint> places = closestSurfacePoints(surface, queries);
  LandmarkFile file;
  for (std::size_t k = 0; k < probes.size(); ++k)
  {
    Landmark landmark;
    landmark.name = probes[k].name;
    const int vertex = nearestVertex(c.source, position(surface, places[k]));
    landmark.source = vertexLocation(vertex);
    landmark.target.kind = LandmarkLocation::Kind::Face;
    landmark.target.surface.triangle = c.truth.truth[vertex].triangle;
    landmark.target.surface.barycentric = c.truth.truth[vertex].barycentric;
    file.landmarks.push_back(landmark);
  }
  for (const auto& names : paths)
  {
    std::vector<int> path;
    for (const char* name : names)
    {
      path.push_back(file.indexOf(name));
    }
    file.closedPaths.push_back(path);
  }
  return file;
}

/// `surface` remeshed twice, the target's vertices moved by `deformation`;
/// the truth is each source vertex's closest point on the undeformed target.
SuiteCase remeshedCase(
  const TriangleMesh& surface, int sourceVertices, int targetVertices, const SpaceMap& deformation)
{
  const Remeshing meshes = remeshTwice(surface, sourceVertices, targetVertices);
  SuiteCase c;
  c.source = meshes.source;
  c.target = meshes.target;
  for (int v = 0; v < c.target.vertexCount(); ++v)
  {
    c.target.points.row(v) = deformation(meshes.target.points.row(v).transpose()).transpose();
  }
  c.deformation = deformation;
  c.truth.truth = projectOntoSurface(meshes.target, c.source.points);
  c.sourceToTarget = mapOf(c.truth.truth, c.target);
  c.targetToSource = mapOf(projectOntoSurface(c.source, meshes.target.points), c.source);
  double deviation = 0.0;
  for (int v = 0; v < c.source.vertexCount(); ++v)
  {
    deviation = std::max(deviation,
      (position(meshes.target, c.truth.truth[v]) - c.source.points.row(v).transpose()).norm());
  }
  c.truthDeviation = deviation / std::sqrt(surfaceArea(meshes.target));
  return c;
}

TriangleMesh compiledMesh(const char* text, const std::string& name)
{
  std::istringstream in(text);
  return readOFF(in, name);
}

/// The landmarks of CGAL's blobby (genus 0, about 0.8 x 0.46 x 0.4), on c
/// made from it. Seen from above it is a rounded rhombus with four side tips
/// (front +x, left +y, back -x, right -y); from the side, a hump in the
/// middle between a blunt front end (the snout) and a long thin back end
/// (the tail). One path round its rim through the four tips and the rim's
/// middle between each two of them (probes 0.3 outside the middle of the
/// chord between the two tips); the hump's top and bottom and the upper and
/// lower sides of the snout and of the tail are interior landmarks, three in
/// each half.
LandmarkFile blobbyLandmarks(const SuiteCase& c, const TriangleMesh& blobby)
{
  return probedLandmarks(c, blobby,
    {{"front", {1.5, 0.0, 0.0}}, {"left", {-0.1, 1.5, 0.0}}, {"back", {-1.5, 0.0, 0.0}},
      {"right", {-0.1, -1.5, 0.0}}, {"top", {-0.1, 0.0, 1.5}}, {"bottom", {-0.1, 0.0, -1.5}},
      {"front_left", {0.25, 0.45, 0.0}}, {"back_left", {-0.4, 0.4, 0.0}},
      {"back_right", {-0.45, -0.4, 0.0}}, {"front_right", {0.3, -0.3, 0.0}},
      {"snout_top", {0.25, 0.09, 0.2}}, {"snout_bottom", {0.25, 0.09, -0.2}},
      {"tail_top", {-0.38, 0.0, 0.2}}, {"tail_bottom", {-0.38, 0.0, -0.2}}},
    {{"front", "front_left", "left", "back_left", "back", "back_right", "right", "front_right"}});
}

/// CGAL's blobby stretched 1.3 x 0.8 and sheared, its thickness tapered
/// along its length; blobbyLandmarks(). The taper thins the tail and
/// thickens the snout, which the hump's landmarks alone cannot pin.
SuiteCase blobbyCase(SuiteSize size)
{
  const bool small = size == SuiteSize::Small;
  const SpaceMap stretch = [](const Eigen::Vector3d& p)
  {
    return Eigen::Vector3d(
      1.3 * p.x() + 0.5 * p.y() * p.y(), 0.8 * p.y() + 0.2 * p.x(), (1.0 + 0.6 * p.x()) * p.z());
  };
  const TriangleMesh surface = compiledMesh(suitemeshes::blobby, "blobby.off");
  SuiteCase c = remeshedCase(surface, small ? 1500 : 8000, small ? 2200 : 12000, stretch);
  c.landmarks = blobbyLandmarks(c, surface);
  c.name = "blobby";
  c.description = "CGAL's blobby.off remeshed twice, the target stretched 1.3 x 0.8, sheared "
                  "and tapered; one path round the rim through its tips and their middles";
  c.genus = 0;
  return c;
}

/// A bulge: the points round `peak` pushed away from `centre`, a point
/// inside the shape under the peak at depth D, by up to `height`, windowed
/// by a Gaussian of standard deviation `width` round the peak; the surface
/// there grows by ((D + height) / D)^2 in area. Each ray from the centre
/// goes onto itself, monotonically while height < e^(1/2) width (the
/// window's steepest slope is e^(-1/2) / width): a smooth injective map of
/// space but at the centre, which is deep inside.
struct Bulge
{
  Eigen::Vector3d centre;
  Eigen::Vector3d peak;
  double width;
  double height;

  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const
  {
    const double window = std::exp(-(p - peak).squaredNorm() / (2.0 * width * width));
    return p + height * window * (p - centre).normalized();
  }
};

/// Proportions: CGAL's blobby with three bulges, each about a fifth of its
/// length across at half height, off the rim so that the cut path's
/// geodesics keep their place: on the hump's top, under the snout and on
/// the tail's top; each doubles the area round its peak, which no smooth
/// global warp does. Then a mild stretch, 1.1 x 0.9. blobbyLandmarks(), at
/// the blobby's places: none is of the bulges, whose peaks are 0.03 to 0.09
/// from the nearest ones (the top, the snout's bottom, the tail's top).
SuiteCase bulgesCase(SuiteSize size)
{
  const bool small = size == SuiteSize::Small;
  // Each height under 1.65 width; the peaks are vertices of blobby.off,
  // rounded, and each centre is about half the shape's thickness under its
  // peak, so that each grows the area there 2.2 to 2.7 times.
  const std::array<Bulge, 3> bulges = {Bulge{{0.0, 0.0, 0.0}, {0.002, 0.078, 0.188}, 0.07, 0.1},
    Bulge{{0.2, 0.07, 0.0}, {0.21, 0.056, -0.091}, 0.05, 0.06},
    Bulge{{-0.3, 0.0, 0.0}, {-0.307, 0.007, 0.119}, 0.055, 0.07}};
  const SpaceMap bulge = [bulges](const Eigen::Vector3d& p)
  {
    Eigen::Vector3d q = p;
    for (const Bulge& b : bulges)
    {
      q = b(q);
    }
    return Eigen::Vector3d(1.1 * q.x(), 0.9 * q.y(), q.z());
  };
  const TriangleMesh surface = compiledMesh(suitemeshes::blobby, "blobby.off");
  SuiteCase c = remeshedCase(surface, small ? 1500 : 8000, small ? 2200 : 12000, bulge);
  c.landmarks = blobbyLandmarks(c, surface);
  c.name = "bulges";
  c.description = "CGAL's blobby.off remeshed twice, the target with three bulges that double "
                  "the area round them, and stretched 1.1 x 0.9; blobby's landmarks and path";
  c.genus = 0;
  return c;
}

/// CGAL's eight (genus 2, 0.49 x 0.21 x 1, holes round z = +-0.256),
/// stretched, bent sideways and tapered. The paper's genus-two cut graph:
/// 4 closed paths, the outer rim, the holes' rims and the front and back
/// midlines bound 4 patches (front and back, left and right).
SuiteCase eightCase(SuiteSize size)
{
  const bool small = size == SuiteSize::Small;
  const SpaceMap taper = [](const Eigen::Vector3d& p)
  {
    return Eigen::Vector3d(
      1.2 * p.x() + 0.3 * p.z() * p.z(), (1.0 + 0.5 * p.z()) * p.y(), 0.9 * p.z() + 0.15 * p.x());
  };
  const TriangleMesh surface = compiledMesh(suitemeshes::eight, "eight.off");
  SuiteCase c = remeshedCase(surface, small ? 1500 : 8000, small ? 2200 : 12000, taper);
  const double hole = 0.256;
  c.landmarks = probedLandmarks(c, surface,
    {{"O_top", {0.0, 0.0, 0.7}}, {"O_bot", {0.0, 0.0, -0.7}}, {"O_ru", {0.45, 0.0, hole}},
      {"O_rw", {0.4, 0.0, 0.0}}, {"O_rl", {0.45, 0.0, -hole}}, {"O_lu", {-0.45, 0.0, hole}},
      {"O_lw", {-0.4, 0.0, 0.0}}, {"O_ll", {-0.45, 0.0, -hole}}, {"A_top", {0.0, 0.0, hole + 0.05}},
      {"A_bot", {0.0, 0.0, hole - 0.05}}, {"A_left", {-0.05, 0.0, hole}},
      {"A_right", {0.05, 0.0, hole}}, {"B_top", {0.0, 0.0, 0.05 - hole}},
      {"B_bot", {0.0, 0.0, -0.05 - hole}}, {"B_left", {-0.05, 0.0, -hole}},
      {"B_right", {0.05, 0.0, -hole}}, {"F_a", {0.0, 0.3, 0.44}}, {"F_m", {0.0, 0.3, 0.0}},
      {"F_b", {0.0, 0.3, -0.44}}, {"K_a", {0.0, -0.3, 0.44}}, {"K_m", {0.0, -0.3, 0.0}},
      {"K_b", {0.0, -0.3, -0.44}}},
    {{"O_top", "O_ru", "O_rw", "O_rl", "O_bot", "F_b", "B_bot", "B_right", "B_top", "F_m", "A_bot",
       "A_right", "A_top", "F_a"},
      {"O_top", "F_a", "A_top", "A_left", "A_bot", "F_m", "B_top", "B_left", "B_bot", "F_b",
        "O_bot", "O_ll", "O_lw", "O_lu"},
      {"O_top", "O_ru", "O_rw", "O_rl", "O_bot", "K_b", "B_bot", "B_right", "B_top", "K_m", "A_bot",
        "A_right", "A_top", "K_a"},
      {"O_top", "K_a", "A_top", "A_left", "A_bot", "K_m", "B_top", "B_left", "B_bot", "K_b",
        "O_bot", "O_ll", "O_lw", "O_lu"}});
  c.name = "eight";
  c.description = "CGAL's eight.off remeshed twice, the target stretched, bent sideways and "
                  "tapered; the paper's cut graph of 4 paths round the holes";
  c.genus = 2;
  return c;
}

/// A limb: a capsule along x (tube radius 0.25 narrowed to 0.2 at the elbow
/// x = 0, length 2.4 between the centres of its hemispherical ends), as a
/// fine surface of revolution for remeshTwice() to resample.
TriangleMesh limbSurface()
{
  const double halfLength = 1.2;
  const double radius = 0.25;
  // Finer than either remeshing (edges of 0.016), so that both resample it.
  const int around = 96;
  const int capRings = 24;
  const int tubeRings = 160;
  std::vector<Eigen::Vector2d> meridian; // (x, distance from the axis), pole to pole
  for (int k = 1; k <= capRings; ++k)
  {
    const double a = pi - 0.5 * pi * k / capRings;
    meridian.emplace_back(-halfLength + radius * std::cos(a), radius * std::sin(a));
  }
  for (int k = 1; k < tubeRings; ++k)
  {
    const double x = -halfLength + 2.0 * halfLength * k / tubeRings;
    meridian.emplace_back(x, radius * (1.0 - 0.2 * std::exp(-(x * x) / (0.25 * 0.25))));
  }
  for (int k = 0; k < capRings; ++k)
  {
    const double a = 0.5 * pi - 0.5 * pi * k / capRings;
    meridian.emplace_back(halfLength + radius * std::cos(a), radius * std::sin(a));
  }
  const int rings = static_cast<int>(meridian.size());
  const int shoulder = rings * around;
  const int hand = shoulder + 1;
  TriangleMesh mesh;
  mesh.points.resize(hand + 1, 3);
  for (int k = 0; k < rings; ++k)
  {
    for (int j = 0; j < around; ++j)
    {
      const double phi = 2.0 * pi * j / around;
      mesh.points.row(k * around + j) << meridian[k].x(), meridian[k].y() * std::cos(phi),
        meridian[k].y() * std::sin(phi);
    }
  }
  mesh.points.row(shoulder) << -halfLength - radius, 0.0, 0.0;
  mesh.points.row(hand) << halfLength + radius, 0.0, 0.0;
  std::vector<Eigen::Vector3i> triangles;
  const auto ring = [around](int k, int j) { return k * around + j % around; };
  for (int j = 0; j < around; ++j)
  {
    // Counter-clockwise seen from outside: x along the rings, phi round them.
    triangles.emplace_back(shoulder, ring(0, j + 1), ring(0, j));
    for (int k = 0; k + 1 < rings; ++k)
    {
      triangles.emplace_back(ring(k, j), ring(k, j + 1), ring(k + 1, j + 1));
      triangles.emplace_back(ring(k, j), ring(k + 1, j + 1), ring(k + 1, j));
    }
    triangles.emplace_back(ring(rings - 1, j), ring(rings - 1, j + 1), hand);
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(f)) = triangles[f].transpose();
  }
  return mesh;
}

/// The limb's pose: the forearm (x > 0.6) turned through 90 degrees about
/// the z axis through the elbow, the turn spread over x in [-0.6, 0.6] by a
/// C2 ramp; the inside of the elbow is compressed to half its length, the
/// outside stretched.
Eigen::Vector3d bendElbow(const Eigen::Vector3d& p)
{
  const double halfWidth = 0.6;
  const double s = std::clamp((p.x() + halfWidth) / (2.0 * halfWidth), 0.0, 1.0);
  const double angle = 0.5 * pi * s * s * s * (10.0 + s * (6.0 * s - 15.0));
  return {std::cos(angle) * p.x() - std::sin(angle) * p.y(),
    std::sin(angle) * p.x() + std::cos(angle) * p.y(), p.z()};
}

/// A pose: the limb against itself bent at the elbow. One path along the
/// limb's top and bottom through its two tips, the top and bottom of the
/// elbow and of the wrist (where the hand's round end meets the forearm),
/// cuts it into an inner and an outer half; the inside and outside of the
/// elbow are interior landmarks. The elbow is the limb's narrowest ring:
/// its probes sit just outside the waist, since from afar the closest
/// points of a concave waist are off it, on either side. On the bent
/// target the path's top and bottom are no geodesics (unlike the inner and
/// outer sides, no symmetry holds them), so the geodesic from the elbow to
/// the hand would cut across the inside of the bend: the wrist's landmarks
/// keep it on the forearm.
SuiteCase limbCase(SuiteSize size)
{
  const bool small = size == SuiteSize::Small;
  SuiteCase c = remeshedCase(limbSurface(), small ? 1500 : 8000, small ? 2200 : 12000, bendElbow);
  c.landmarks = probedLandmarks(c, limbSurface(),
    {{"shoulder", {-2.0, 0.0, 0.0}}, {"elbow_top", {0.0, 0.0, 0.3}}, {"hand", {2.0, 0.0, 0.0}},
      {"elbow_bottom", {0.0, 0.0, -0.3}}, {"elbow_inside", {0.0, 0.3, 0.0}},
      {"elbow_outside", {0.0, -0.3, 0.0}}, {"wrist_top", {1.2, 0.0, 0.4}},
      {"wrist_bottom", {1.2, 0.0, -0.4}}},
    {{"shoulder", "elbow_top", "wrist_top", "hand", "wrist_bottom", "elbow_bottom"}});
  c.name = "limb_bend";
  c.description = "a capsule limb remeshed twice, the target's forearm bent through 90 degrees "
                  "at the elbow (a pose); one path along it through both tips";
  c.genus = 0;
  return c;
}

/// The C2 step that bendElbow() spreads its turn with: 0 up to t = 0, 1
/// from t = 1.
double smoothStep(double t)
{
  const double s = std::clamp(t, 0.0, 1.0);
  return s * s * s * (10.0 + s * (6.0 * s - 15.0));
}

/// The integral of smoothStep() from 0 to t.
double smoothStepIntegral(double t)
{
  if (t >= 1.0)
  {
    return t - 0.5;
  }
  const double s = std::max(t, 0.0);
  return s * s * s * s * (2.5 + s * (s - 3.0));
}

/// The limb's proportions changed: its upper arm stretched 1.4 times along
/// x over [-0.85, -0.45], ramped to 1 over 0.25 on either side, the
/// shoulder's end moved out by the 0.26 the stretch adds (the elbow and the
/// forearm stay); its forearm thickened 1.6 times over [0.45, 0.85], ramped
/// over [0.15, 0.45] and [0.85, 1.1]. x goes through an increasing map and
/// each ring is scaled about the axis: a smooth (C2) bijection of space.
Eigen::Vector3d thickenLimb(const Eigen::Vector3d& p)
{
  const double ramp = 0.25;
  const double start = -1.1;
  const double end = -0.45;
  // The stretch's rate, 0.4 over [start + ramp, end], integrated up to x;
  // less the whole of it, so that it is 0 from the elbow on.
  const double stretch = 0.4 * ramp *
    (smoothStepIntegral((p.x() - start) / ramp) - smoothStepIntegral((p.x() - end) / ramp) -
      (end - start) / ramp);
  const double thick = smoothStep((p.x() - 0.15) / 0.3) * smoothStep((1.1 - p.x()) / 0.25);
  const double scale = 1.0 + 0.6 * thick;
  return {p.x() + stretch, scale * p.y(), scale * p.z()};
}

/// Proportions: the limb against itself with a stretched upper arm and a
/// thickened forearm (thickenLimb()), no pose; the target is still a
/// surface of revolution, so the path along its top and bottom is made of
/// shortest paths. limbCase()'s landmarks and path, and the top and bottom
/// of the shoulder's ring where its round end meets the upper arm, as the
/// wrist's: without them the stretch would be spread over the path from
/// the shoulder's tip to the elbow, round end and all.
SuiteCase limbThickCase(SuiteSize size)
{
  const bool small = size == SuiteSize::Small;
  SuiteCase c = remeshedCase(limbSurface(), small ? 1500 : 8000, small ? 2200 : 12000, thickenLimb);
  c.landmarks = probedLandmarks(c, limbSurface(),
    {{"shoulder", {-2.0, 0.0, 0.0}}, {"shoulder_top", {-1.2, 0.0, 0.4}},
      {"elbow_top", {0.0, 0.0, 0.3}}, {"wrist_top", {1.2, 0.0, 0.4}}, {"hand", {2.0, 0.0, 0.0}},
      {"wrist_bottom", {1.2, 0.0, -0.4}}, {"elbow_bottom", {0.0, 0.0, -0.3}},
      {"shoulder_bottom", {-1.2, 0.0, -0.4}}, {"elbow_inside", {0.0, 0.3, 0.0}},
      {"elbow_outside", {0.0, -0.3, 0.0}}},
    {{"shoulder", "shoulder_top", "elbow_top", "wrist_top", "hand", "wrist_bottom", "elbow_bottom",
      "shoulder_bottom"}});
  c.name = "limb_thick";
  c.description = "a capsule limb remeshed twice, the target's upper arm stretched 1.4 times "
                  "and its forearm thickened 1.6 times; limb_bend's landmarks and the "
                  "shoulder's ring";
  c.genus = 0;
  return c;
}
/// A pose and proportions for CGAL's cow (head at +x, up +y, mirror
/// symmetric in z; hooves at y = -0.3, knees at y = -0.15): every leg bent
/// through 12 degrees below the knee (the front legs forwards, the hind
/// ones backwards), spread over y in [-0.3, -0.15] by a C2 ramp about the
/// knee; then the trunk (y above -0.15, ramped over 0.1) thickened 1.2
/// times in z and the whole stretched 1.2 times along x.
Eigen::Vector3d bendLegsAndStretch(const Eigen::Vector3d& p)
{
  const double knee = -0.15;
  const bool front = p.x() > -0.1;
  const double angle =
    (front ? 1.0 : -1.0) * (12.0 * pi / 180.0) * smoothStep((knee - p.y()) / 0.15);
  const double pivot = front ? 0.12 : -0.38;
  const double dx = p.x() - pivot;
  const double dy = p.y() - knee;
  const double x = pivot + std::cos(angle) * dx - std::sin(angle) * dy;
  const double y = knee + std::sin(angle) * dx + std::cos(angle) * dy;
  const double trunk = smoothStep((y - knee) / 0.1);
  return {1.2 * x, y, (1.0 + 0.2 * trunk) * p.z()};
}

/// Places on CGAL's cow for quadrupedCase(): the sagittal silhouette
/// (mid-plane, z = 0) from the muzzle over the head, back and tail and
/// under the belly and neck back to it; hooves, knees, horn and ear tips,
/// the "_a" ones on the cow's right (+z). Each at one of the cow's vertices.
const std::vector<Probe>& quadrupedProbes()
{
  static const std::vector<Probe> probes{{"muzzle", {0.4967, 0.1600, 0.0001}},
    {"forehead", {0.3592, 0.2783, 0.0}}, {"withers", {0.1497, 0.2151, 0.0}},
    {"tail_root", {-0.4074, 0.2311, 0.0}}, {"tail", {-0.5000, -0.1509, 0.0182}},
    {"perineum", {-0.4261, -0.0270, 0.0}}, {"belly", {-0.0892, -0.1331, 0.0}},
    {"chest", {0.1332, -0.1108, 0.0}}, {"dewlap", {0.2450, 0.0060, 0.0}},
    {"throat", {0.3452, 0.1095, 0.0}}, {"front_a", {0.1247, -0.3013, 0.0878}},
    {"front_b", {0.1247, -0.3013, -0.0878}}, {"hind_b", {-0.3542, -0.3062, -0.1014}},
    {"hind_a", {-0.3542, -0.3062, 0.1014}}, {"knee_front_a", {0.1218, -0.1543, 0.0780}},
    {"knee_front_b", {0.1218, -0.1543, -0.0780}}, {"knee_hind_a", {-0.4093, -0.1267, 0.0730}},
    {"knee_hind_b", {-0.4093, -0.1267, -0.0730}}, {"horn_a", {0.4136, 0.3062, 0.0742}},
    {"horn_b", {0.4136, 0.3062, -0.0742}}, {"ear_a", {0.3132, 0.2662, 0.1391}},
    {"ear_b", {0.3132, 0.2662, -0.1391}}};
  return probes;
}

/// A quadruped against itself in another pose and proportions
/// (bendLegsAndStretch()): CGAL's cow remeshed twice, cut along its
/// sagittal silhouette (left and right halves, each with two legs, a horn
/// and an ear inside: the hard case for protrusions), or, with
/// `legsOnThePath`, round its four hooves (the way that keeps the legs off
/// the parts' interiors), the same landmarks either way.
SuiteCase quadrupedCase(SuiteSize size, bool legsOnThePath)
{
  const bool small = size == SuiteSize::Small;
  const TriangleMesh cow = compiledMesh(suitemeshes::cow, "cow.off");
  SuiteCase c = remeshedCase(cow, small ? 3000 : 12000, small ? 3400 : 18000, bendLegsAndStretch);
  const std::vector<std::vector<const char*>> sagittal{{"muzzle", "forehead", "withers",
    "tail_root", "tail", "perineum", "belly", "chest", "dewlap", "throat"}};
  // Between the front and between the hind legs through the chest and the
  // perineum: round the hooves alone, the geodesic between the bent hind
  // legs of the full-size target takes the way round the tail instead.
  const std::vector<std::vector<const char*>> hooves{
    {"front_a", "chest", "front_b", "hind_b", "perineum", "hind_a"}};
  c.landmarks = probedLandmarks(c, cow, quadrupedProbes(), legsOnThePath ? hooves : sagittal);
  c.name = legsOnThePath ? "quadruped_legs" : "quadruped_sagittal";
  c.description = std::string("CGAL's cow remeshed twice, the target's legs bent 12 degrees "
                              "below the knees, its trunk thickened and the whole stretched "
                              "1.2 times; ") +
    (legsOnThePath ? "one path round the four hooves, the chest and the perineum, the rest inside"
                   : "one path along the sagittal silhouette, hooves, knees, horns and ears "
                     "inside");
  c.genus = 0;
  return c;
}
} // namespace

std::vector<SuiteCase> generateSuite(SuiteSize size)
{
  return {torusCase(size), sheetCase(size), blobbyCase(size), eightCase(size), limbCase(size),
    bulgesCase(size), limbThickCase(size), quadrupedCase(size, false), quadrupedCase(size, true)};
}

} // namespace densecorr
