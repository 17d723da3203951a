// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Isopoints_h
#define densecorr_Isopoints_h

#include "densecorr/Mesh.h"
#include "densecorr/MeshMap.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <vector>

namespace densecorr
{

/// A point where an isocurve of a distance field meets the mesh: at vertex
/// `edgeTail` when t is 0, else on edge (edgeTail, edgeHead) at
/// (1-t) * tail + t * head with 0 < t < 1.
struct Isopoint
{
  int edgeTail = -1;
  int edgeHead = -1;
  double t = 0.0;
  /// Which isocurve, 0 .. levels - 1 from the seed outwards.
  int isocurve = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();

  bool isVertex() const { return t == 0.0; }
};

/// The isocurve values: `count` levels spaced evenly strictly between 0 and
/// the largest finite distance, value k = (k + 1) * max / (count + 1).
/// Throws densecorr::Error when count < 1 or no distance is finite and positive.
Eigen::VectorXd isocurveLevels(const Eigen::VectorXd& distance, int count);

/// The isopoints of every level on mesh, sorted by isocurve, then by edge.
/// Each edge crossed by a level gives one isopoint; a vertex whose distance
/// equals a level gives one (and its edges none for that level).
///
/// Inputs:
///   mesh  #V by 3 points, #F by 3 triangles
///   distance  #V distances (infinite ones are never crossed)
///   levels  the isocurve values, increasing
std::vector<Isopoint> extractIsopoints(
  const TriangleMesh& mesh, const Eigen::VectorXd& distance, const Eigen::VectorXd& levels);

/// Carries source isopoints to the target (docs/METHOD.md, stage 6): a vertex
/// through the map; an edge point interpolates the images of the edge's two
/// vertices at the same ratio and is projected onto the closest point of the
/// target. Throws densecorr::Error naming the first isopoint whose vertex has
/// no image.
///
/// Inputs:
///   isopoints  as extractIsopoints() gives them on the source
///   sourceToTarget  the map of the source's vertices
///   target  the target mesh
std::vector<SurfacePoint> carryIsopoints(const std::vector<Isopoint>& isopoints,
  const MeshMap& sourceToTarget, const TriangleMesh& target);

/// The closest point of mesh to each query point, through a
/// ClosestPointIndex (ClosestPoint.h).
///
/// Inputs:
///   mesh  the surface; densecorr::Error when it has no triangle
///   queries  #Q by 3 points in space
/// Returns #Q face SurfacePoints (vertex -1; a unit weight at a corner).
std::vector<SurfacePoint> projectOntoSurface(const TriangleMesh& mesh, const Points& queries);

/// The deformed target: target vertex j moved to its image on the source,
/// targetToSource.point row j (rows without an image keep their position).
TriangleMesh deformedTarget(const TriangleMesh& target, const MeshMap& targetToSource);

/// Isopoint errors: for each isopoint, the distance between its source
/// position and the position its carried point has on the deformed target
/// (same triangle and weights, deformed corners).
Eigen::VectorXd isopointErrors(const std::vector<Isopoint>& isopoints,
  const std::vector<SurfacePoint>& carried, const TriangleMesh& deformed);

/// Everything the isopoint evaluation gives.
struct IsopointEvaluation
{
  Eigen::VectorXd levels;
  std::vector<Isopoint> sourceIsopoints;
  std::vector<SurfacePoint> targetIsopoints;
  /// Positions of targetIsopoints on the target.
  std::vector<Eigen::Vector3d> targetPositions;
  TriangleMesh deformed;
  Eigen::VectorXd errors;
};

struct IsopointOptions
{
  int isocurves = 10;
};

/// Runs the steps above from a per-vertex distance field of the source.
IsopointEvaluation evaluateIsopoints(const TriangleMesh& source, const TriangleMesh& target,
  const MeshMap& sourceToTarget, const MeshMap& targetToSource, const Eigen::VectorXd& distance,
  const IsopointOptions& options = {});

} // namespace densecorr

#endif
