// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_PathCutter_h
#define densecorr_PathCutter_h

#include "densecorr/GeodesicPath.h"
#include "densecorr/Landmarks.h"
#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <functional>
#include <string>
#include <vector>

namespace densecorr
{

/// Landmarks and closed paths as the cutter needs them (from a landmark file
/// resolved on one side's mesh).
struct CutInput
{
  /// #L landmark positions on the mesh.
  std::vector<SurfacePoint> landmarks;
  /// #L names, used in messages.
  std::vector<std::string> names;
  /// Each closed path: a cyclic sequence of landmark indices (>= 3).
  std::vector<std::vector<int>> closedPaths;
  /// Each open path (slit): landmark indices from a landmark on a closed or
  /// earlier open path to a tip (>= 2).
  std::vector<std::vector<int>> openPaths;
};

/// The landmarks of `file` resolved on `mesh` for `side`; throws
/// densecorr::Error naming the file, landmark and mesh on bad indices.
CutInput makeCutInput(
  const LandmarkFile& file, Side side, const TriangleMesh& mesh, const std::string& meshName);

struct CutOptions
{
  GeodesicMethod method = GeodesicMethod::Smooth;
  /// Parts that are not topological disks are errors unless this is set;
  /// then they are kept and listed in CutResult::warnings.
  bool allowNonDiskParts = false;
  /// A landmark whose largest barycentric weight exceeds 1 - snap reuses that
  /// vertex; one whose smallest weight is below snap lies on the opposite
  /// edge. Keeps needle triangles out of the refined mesh.
  double snap = 1e-3;
  /// Called with the fraction done, in [0, 1].
  std::function<void(double)> progress;
};

/// One segment of the cut: the geodesic between two consecutive landmarks of
/// one or more closed paths, or of one open path.
struct CutSegment
{
  int from = -1;
  int to = -1;
  /// The closed paths that contain this segment (in either direction).
  std::vector<int> paths;
  /// The open path it belongs to, or -1 (then `paths` is not empty).
  int openPath = -1;
  /// 3-D length of the geodesic.
  double length = 0.0;
  /// The geodesic's points, #P by 3, from `from` to `to`.
  Points points;
  /// Ids of those points in the uncut refined mesh (see CutResult::uncutPoint).
  std::vector<int> uncutPoints;
};

/// One part of the cut mesh.
struct CutPart
{
  /// Landmark indices with a copy in the part, ascending.
  std::vector<int> landmarks;
  int triangles = 0;
  int vertices = 0;
  int boundaryLoops = 0;
  int eulerCharacteristic = 0;
  /// (2 - eulerCharacteristic - boundaryLoops) / 2.
  int genus = 0;
  bool isDisk() const { return eulerCharacteristic == 1 && boundaryLoops == 1; }
};

/// The mesh cut into parts. Points are: the input points in input order, then
/// the points the cut added (landmarks, path crossings), then the copies made
/// by cutting. Triangles have counter-clockwise orientation like the input.
struct CutResult
{
  TriangleMesh mesh;
  /// #F part of each triangle (0-based, parts numbered by their first triangle).
  Indices partOfTriangle;
  /// #F input triangle that contains each triangle.
  Indices inputTriangleOfTriangle;
  /// #V input point id of each point, -1 for points the cut added.
  Indices originalPoint;
  /// #V input triangle each point lies in, and #V by 3 its barycentric weights there.
  Indices inputTriangle;
  Points inputBarycentric;
  /// #V id of the point before cutting: the copies of one seam point share it.
  Indices uncutPoint;
  /// #V landmark index at each point, -1 elsewhere.
  Indices landmarkOfPoint;
  std::vector<CutPart> parts;
  std::vector<CutSegment> segments;
  /// Things the user should know that did not stop the cut.
  std::vector<std::string> warnings;
};

/// Cuts `mesh` along geodesics joining consecutive landmarks of each closed
/// path into parts that are topological disks (docs/FORMATS.md; docs/METHOD.md, stage 1).
/// Segments whose geodesics meet no other are kept. Those that touch others
/// (the two out to a fingertip and back, running up the same side of the
/// finger) or pass through a landmark are routed round the segments placed
/// before them, a triangle apart where there is room; the pairs of a small
/// group are tried in every order and the shortest total kept. A detour
/// leaves each of its landmarks between the same neighbouring segments as
/// its geodesic, and is listed in CutResult::warnings. `meshName` is used in
/// messages. Throws densecorr::Error when segments with no common landmark
/// cross (a detour round one's end would make another cut than the one
/// asked for), when segments still meet because no route keeps them apart,
/// when a segment cannot be found, or when a part is not a disk (unless
/// options.allowNonDiskParts).
CutResult cutAlongPaths(const TriangleMesh& mesh, const CutInput& input,
  const CutOptions& options = {}, const std::string& meshName = "mesh");

} // namespace densecorr

#endif
