// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_SuiteGenerator_h
#define densecorr_SuiteGenerator_h

#include "densecorr/GroundTruth.h"
#include "densecorr/Isopoints.h"
#include "densecorr/Landmarks.h"
#include "densecorr/Mesh.h"

#include <functional>
#include <string>
#include <vector>

namespace densecorr
{

/// A surface x(u, v) over the parameter square [0, 1]^2.
using ParametricSurface = std::function<Eigen::Vector3d(double u, double v)>;

/// A grid tessellation of (u, v) in [0, 1]^2 with n by m cells, cell (i, j)
/// split into triangles 2 (i m + j) = (i, j), (i+1, j), (i+1, j+1) and
/// 2 (i m + j) + 1 = (i, j), (i+1, j+1), (i, j+1). Periodic: both directions
/// wrap round (a torus, as testing::torus() makes it), vertex (i, j) is
/// i m + j; otherwise a disk, vertex (i, j) is i (m + 1) + j.
struct ParameterGrid
{
  int n = 1;
  int m = 1;
  bool periodic = false;

  int columns() const { return periodic ? n : n + 1; }
  int rows() const { return periodic ? m : m + 1; }
  int vertex(int i, int j) const;
  /// The (u, v) of vertex v.
  Eigen::Vector2d parameter(int v) const;
  /// The mesh with vertex v at surface(parameter(v)).
  TriangleMesh tessellate(const ParametricSurface& surface) const;
  /// The grid triangle holding parameter point p (in [0, 1]^2) and its
  /// weights there.
  SurfacePoint locate(const Eigen::Vector2d& p) const;
};

/// The map of every vertex of grid `from` to the point of `to` with the same
/// parameters; `target` is `to` tessellated (for the positions).
MeshMap parameterMap(
  const ParameterGrid& from, const ParameterGrid& to, const TriangleMesh& target);

/// A map of space onto itself.
using SpaceMap = std::function<Eigen::Vector3d(const Eigen::Vector3d& p)>;

/// Two isotropic remeshings of one surface (CGAL's isotropic_remeshing, which
/// keeps every vertex on the input surface), with edges of the length that
/// tiles the surface with `sourceVertices` and `targetVertices` vertices in
/// equilateral triangles; CGAL ends with 15-55% more vertices than that.
struct Remeshing
{
  TriangleMesh source;
  /// The target before any deformation.
  TriangleMesh target;
};
Remeshing remeshTwice(const TriangleMesh& surface, int sourceVertices, int targetVertices);

/// One source/target pair with ground truth, for the benchmark suite.
///
/// Parametric cases tessellate one parametric surface, (u, v) in [0, 1]^2, on
/// two grids, and move the target by a known smooth map; the true image of a
/// point is the target point with the same (u, v): on the target's
/// piecewise-linear surface, the point of its grid triangle with the same
/// parameter-space weights. Exact by construction.
///
/// Remeshed cases remesh one surface twice (remeshTwice()) and move the
/// target's vertices by `deformation`; the true image of a source vertex is
/// its closest point on the undeformed target, carried by its triangle and
/// weights. Exact up to the two tessellations' distance from each other
/// (`truthDeviation`).
struct SuiteCase
{
  std::string name;
  std::string description;
  int genus = 0;
  TriangleMesh source;
  TriangleMesh target;
  /// Landmarks at semantic places (extremities, tips, rims), at vertices of
  /// the source and at their true images on the target; closed paths that cut
  /// both meshes into disks (none for a disk).
  LandmarkFile landmarks;
  /// The true image of each source vertex on the target.
  GroundTruth truth;
  /// The exact maps both ways (TargetPoint / SourcePoint: positions on the
  /// other mesh), as `densecorr map` would write them if it were perfect.
  MeshMap sourceToTarget;
  MeshMap targetToSource;
  /// The known map of space that made the target from the source's surface:
  /// the true image of source vertex v is deformation(v), up to the
  /// tessellations' chord error. Empty where the target is not the source's
  /// surface moved (sheet_bend: a flat sheet against a rippled one).
  SpaceMap deformation;
  /// How far the ground truth may be from the correspondence of the shared
  /// surface: the largest distance from a source vertex to its true point on
  /// the undeformed target, over sqrt(target area). 0 where exact.
  double truthDeviation = 0.0;
};

enum class SuiteSize
{
  /// A few thousand vertices per mesh, for the tests.
  Small,
  /// Tens of thousands of vertices per mesh, for the benchmark.
  Full
};

/// The cases:
/// - "torus" (genus 1: two tessellations of a torus, the target stretched and
///   sheared non-isometrically; a cut graph of 4 closed paths);
/// - "sheet_bend" (a disk: a rippled square sheet against a finer one rolled
///   through 144 degrees and stretched along its length);
/// - "blobby" (genus 0: CGAL's blobby.off remeshed twice, the target
///   stretched and sheared; one path round its six tips' middle);
/// - "eight" (genus 2: CGAL's eight.off remeshed twice, the target stretched
///   and tapered; 4 closed paths round the holes, as in the paper);
/// - "limb_bend" (genus 0: a capsule with an elbow, remeshed twice, the
///   target's forearm bent through 90 degrees at the elbow: a pose);
/// - "bulges" (genus 0: CGAL's blobby.off remeshed twice, the target with
///   three local bulges that double the area round their peaks, and mildly
///   stretched; blobby's landmarks, none on a bulge);
/// - "limb_thick" (genus 0: the capsule limb remeshed twice, the target's
///   upper arm stretched 1.4 times along its length and its forearm
///   thickened 1.6 times, both over a band with smooth ramps).
/// - "quadruped_sagittal" (genus 0: CGAL's cow remeshed twice, the target's
///   legs bent 12 degrees below the knees, its trunk thickened 1.2 times and
///   the whole stretched 1.2 times; one path along the sagittal silhouette,
///   hooves, knees, horn and ear tips inside the two halves: protrusions
///   inside parts, which the automatic slits open);
/// - "quadruped_legs" (the same pair and landmarks, the path round the four
///   hooves instead: the comparison for the sagittal cut).
/// "bulges" and "limb_thick" change the shapes' proportions locally, beyond
/// what a smooth global warp does: the true map's area distortion varies
/// from place to place.
/// The meshes of CGAL are compiled in (Data/suite/): nothing is read.
std::vector<SuiteCase> generateSuite(SuiteSize size);

} // namespace densecorr

#endif
