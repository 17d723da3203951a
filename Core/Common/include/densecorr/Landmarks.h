// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_Landmarks_h
#define densecorr_Landmarks_h

#include "densecorr/Mesh.h"
#include "densecorr/SurfacePoint.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace densecorr
{

/// Which mesh of a source/target pair a landmark location refers to.
enum class Side
{
  Source,
  Target
};

/// "source" or "target", as the key in a landmark file.
const char* sideName(Side side);

/// Where a landmark lies on one mesh, as written in the file (unresolved).
///
/// A vertex or a face location is a SurfacePoint, as the file gives it: not
/// yet checked against a mesh, so a vertex has no triangle yet and face
/// weights are as written (summing to 1 within the format's tolerance);
/// resolveLandmarks() completes them. What a location adds to a
/// SurfacePoint is the third kind, a point in space: it becomes a
/// SurfacePoint only on a given mesh, by snapping.
struct LandmarkLocation
{
  enum class Kind
  {
    Vertex, ///< point `surface.vertex` of the mesh
    Face,   ///< on triangle `surface.triangle`, weights `surface.barycentric`
    Point   ///< `point` in space, snapped to the closest point of the surface
  };
  Kind kind = Kind::Vertex;
  SurfacePoint surface;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

/// A named pair of corresponding locations.
struct Landmark
{
  std::string name;
  LandmarkLocation source;
  LandmarkLocation target;

  const LandmarkLocation& on(Side side) const { return side == Side::Source ? source : target; }
};

/// The contents of a `*.landmarks.json` file (FORMATS.md, version 1).
///
/// Besides the per-entry rules of FORMATS.md, a closed path must name at
/// least 3 landmarks: FORMATS.md makes a path cyclic with each landmark at
/// most once, so a 2-landmark path would consist of the segments A-B and B-A,
/// which are the same segment and hence one shared geodesic walked twice;
/// it encloses nothing and cannot cut the surface. An open path (optional key
/// `open_paths`) names at least 2 landmarks, each once, starts at a landmark
/// on a closed path or on an earlier open path, and shares no other landmark
/// with any path (but as the start of a later open path); open paths need a
/// closed path.
struct LandmarkFile
{
  std::vector<Landmark> landmarks;
  /// Each path lists indices into `landmarks`; the last connects to the first.
  std::vector<std::vector<int>> closedPaths;
  /// Each open path (a slit) lists indices into `landmarks`, from a landmark
  /// on a closed path or on an earlier open path to a tip; the cut opens the
  /// part along it without dividing it (FORMATS.md, `open_paths`).
  std::vector<std::vector<int>> openPaths;
  /// Where the landmarks came from; every error message starts with it.
  std::string fileName;

  /// The index of the landmark called `name`, or -1.
  int indexOf(const std::string& name) const;
  /// For each landmark, whether it belongs to some closed or open path (a
  /// boundary landmark) rather than being an interior landmark.
  std::vector<bool> boundaryLandmarks() const;
};

/// Whether two locations are the same, to the bit: the same kind, and the
/// same vertex, triangle and weights, or point, as that kind has.
bool sameLocation(const LandmarkLocation& a, const LandmarkLocation& b);

/// Whether `a` and `b` give the same landmarks on `side`: the same names in
/// the same order, each at the same location there (to the bit), and the
/// same closed and open paths; the other side and the file names are not
/// compared.
/// A stage that works on that side's mesh only gives the same result for
/// both.
bool sameSide(const LandmarkFile& a, const LandmarkFile& b, Side side);

/// Checks open paths (FORMATS.md, `open_paths`) against the closed paths,
/// both as indices into the landmarks called `names`: each open path names
/// landmarks in range, at least 2 of them, each once; there is a closed
/// path; it starts at a landmark on a closed path or on an earlier open
/// path; and no other of its landmarks is on a closed path or on another
/// open path, but as the start of a later one (open paths are trees hanging
/// off the closed paths: only a start is shared). Every reader and writer
/// of open paths applies it. Throws the error "fileName: where[j]: ..." for
/// open path j.
void checkOpenPaths(const std::vector<std::vector<int>>& closedPaths,
  const std::vector<std::vector<int>>& openPaths, const std::vector<std::string>& names,
  const std::string& fileName, const std::vector<std::string>& where);

/// Reads and checks a landmark file. Throws densecorr::Error, starting with
/// fileName and naming the offending entry, on anything FORMATS.md forbids.
LandmarkFile readLandmarks(const std::string& fileName);

/// The same from the text of a file; fileName is used in messages only.
LandmarkFile parseLandmarks(const std::string& json, const std::string& fileName);

/// Writes `file` in the format readLandmarks() reads, so that reading it back
/// gives the same landmarks and paths (doubles are written to round-trip).
/// Throws densecorr::Error, naming fileName and the entry, when `file` breaks
/// a rule of the format, and writes nothing then.
void writeLandmarks(const LandmarkFile& file, const std::string& fileName);

/// The text writeLandmarks() writes, checked the same way, for a caller that
/// writes it itself (to a temporary, renamed into place on success).
std::string formatLandmarks(const LandmarkFile& file, const std::string& fileName);

/// Places the landmarks of one side on its mesh.
///
/// A vertex location becomes a vertex SurfacePoint (triangle: one incident
/// triangle, unit weight at that corner). A face location keeps its triangle
/// and weights, rescaled to sum exactly to 1; a weight of exactly 1 makes it
/// a vertex SurfacePoint. A point location is snapped with
/// closestSurfacePoints() (ClosestPoint.h).
///
/// Throws densecorr::Error naming the file, the landmark, the side and
/// meshName when a vertex or face index is out of range, a vertex is used by
/// no triangle, or two landmarks resolve to the same point of the surface
/// (positions within 1e-9 of the bounding-box diagonal).
///
/// Inputs:
///   file  landmarks as read by readLandmarks()
///   side  which location of each landmark to resolve
///   mesh  the mesh of that side (with at least one triangle)
///   meshName  the mesh's name for messages, e.g. its file name
/// Outputs:
///   snapDistances  if not null, resized to the landmark count: how far each
///     point location was moved onto the surface (0 for vertex and face)
/// Returns one SurfacePoint per landmark, in file order.
std::vector<SurfacePoint> resolveLandmarks(const LandmarkFile& file, Side side,
  const TriangleMesh& mesh, const std::string& meshName,
  std::vector<double>* snapDistances = nullptr);

} // namespace densecorr

#endif
