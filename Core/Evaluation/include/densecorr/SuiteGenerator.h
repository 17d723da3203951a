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

/// One source/target pair with exact ground truth, for the benchmark suite.
///
/// Both meshes tessellate one parametric surface, (u, v) in [0, 1]^2, on
/// different grids; the target is then moved by a known smooth map. The true
/// image of a point is the target point with the same (u, v): on the
/// target's piecewise-linear surface, the point of its grid triangle with the
/// same parameter-space barycentric weights.
struct SuiteCase
{
  std::string name;
  std::string description;
  int genus = 0;
  TriangleMesh source;
  TriangleMesh target;
  /// Landmarks at vertices of both grids, and closed paths along parameter
  /// lines (a cut graph of 4 patches for the torus; none for a disk).
  LandmarkFile landmarks;
  /// The true image of each source vertex on the target.
  GroundTruth truth;
  /// The exact maps both ways (TargetPoint / SourcePoint: positions on the
  /// other mesh), as `densecorr map` would write them if it were perfect.
  MeshMap sourceToTarget;
  MeshMap targetToSource;
};

enum class SuiteSize
{
  /// A few thousand vertices per mesh, for the tests.
  Small,
  /// Tens of thousands of vertices per mesh, for the benchmark.
  Full
};

/// The cases: "torus" (genus 1: two tessellations of a torus, the target
/// stretched and sheared non-isometrically) and "sheet_bend" (a disk: a
/// rippled square sheet against a finer one rolled through 144 degrees and
/// stretched along its length).
std::vector<SuiteCase> generateSuite(SuiteSize size);

} // namespace densecorr

#endif
