// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_MarkupsLandmarks_h
#define densecorr_MarkupsLandmarks_h

#include "densecorr/Landmarks.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace densecorr
{

/// The landmarks of one mesh, as a per-mesh landmark file gives them
/// (FORMATS.md, "Per-mesh landmark files: 3D Slicer markups, .fcsv, CSV"):
/// labelled positions, and closed and open curves through some of them.
struct MeshLandmarks
{
  struct Point
  {
    /// Unique within the file; the two meshes' points correspond by label.
    std::string label;
    /// In the mesh's coordinates: a position given in RAS is converted.
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Where the file gives it, for messages: `markup "F", control point 2`
    /// or `line 5`.
    std::string where;
  };
  /// A curve through some of the points, in order: a closed curve (a closed
  /// path, the last point connecting back to the first; at least 3 points)
  /// or an open curve (an open path, a slit, from its first point to its
  /// tip; at least 2 points).
  struct Curve
  {
    /// Indices into `points`, in the curve's order.
    std::vector<int> points;
    /// Where the file gives it, for messages: `markup "rim"`.
    std::string where;
  };
  using ClosedCurve = Curve;
  using OpenCurve = Curve;
  std::vector<Point> points;
  std::vector<ClosedCurve> closedCurves;
  /// In order: each starts at a point of a closed curve or of an earlier
  /// open curve, and shares no other point with any curve (FORMATS.md,
  /// `open_paths`).
  std::vector<OpenCurve> openCurves;
  /// Where the landmarks came from; every error message starts with it.
  std::string fileName;
};

/// The kinds of per-mesh landmark files.
enum class MeshLandmarkFormat
{
  SlicerMarkups, ///< 3D Slicer's markups JSON, `.mrk.json`
  SlicerFcsv,    ///< 3D Slicer's older point list, `.fcsv`
  Csv            ///< a table with a header, `.csv`
};

/// The format a file name stands for by its ending, in any letter case:
/// `.mrk.json`, `.fcsv` or `.csv`; none for any other name.
std::optional<MeshLandmarkFormat> meshLandmarkFormatOf(const std::string& fileName);

/// The endings meshLandmarkFormatOf() knows, for messages.
extern const char* const meshLandmarkEndings;

/// Reads the landmarks of one mesh from the text of a file in `format`;
/// fileName is used in messages only. Throws densecorr::Error, starting
/// with fileName and naming the markup, the line and the label at fault, on
/// anything FORMATS.md does not allow: malformed JSON or rows, a coordinate
/// system other than LPS or RAS, a missing, empty or repeated label, a
/// coordinate that is not a finite number, a point that was never placed,
/// a closed curve of fewer than 3 points, an open curve that breaks the
/// rules of open paths (FORMATS.md, `open_paths`), a file with no landmark.
/// In 3D Slicer's markups, an open curve (`"Curve"`) starts at the point of
/// a closed curve or an earlier open curve that has the label of its first
/// control point (the one label a file may give twice; that control point's
/// position is not read).
MeshLandmarks parseMeshLandmarks(
  const std::string& text, MeshLandmarkFormat format, const std::string& fileName);

/// The same from a file, its format chosen by its name (meshLandmarkFormatOf);
/// a name of no known format is an error too.
MeshLandmarks readMeshLandmarks(const std::string& fileName);

/// The landmark file of a pair of meshes from the landmarks of each.
///
/// Landmarks correspond by label and come in the source file's order, each
/// location a point, snapped to its mesh by resolveLandmarks(). Each closed
/// curve of the source becomes a closed path; the target must have the same
/// closed curves, each naming the same labels in the same cyclic order (it
/// may start at another of them), or none at all: a mesh that draws no
/// closed curve takes the other's, so that paths picked or typed once serve
/// both meshes. Open curves become open paths the same way, in the source's
/// order: the target must have the same open curves, each naming the same
/// labels in the same order, or none at all. The result's fileName names
/// both files.
///
/// Throws densecorr::Error naming the file and the labels at fault when a
/// label is on one mesh only, or a closed or open curve has no counterpart
/// on the other mesh or names its labels in another order.
LandmarkFile pairMeshLandmarks(const MeshLandmarks& source, const MeshLandmarks& target);

/// The text of a file of one mesh's landmarks in `format`, as
/// readMeshLandmarks() reads it back (positions to the last bit):
/// SlicerMarkups writes the points on no curve as one point list, each
/// closed curve as a closed-curve markup and each open curve as an open
/// curve (`"Curve"`), in LPS; Csv writes `name,x,y,z` and has no curves.
/// Throws densecorr::Error, naming fileName, for what the format cannot
/// hold: curves in a CSV, a point on two closed curves in 3D Slicer's
/// markups (whose labels are unique within a file), any .fcsv (write
/// .mrk.json, which 3D Slicer reads too), and for landmarks that
/// checkMeshLandmarks() rejects.
std::string formatMeshLandmarks(
  const MeshLandmarks& landmarks, MeshLandmarkFormat format, const std::string& fileName);

/// Checks landmarks that come as data rather than from a file (a VTK point
/// set), as the readers check a file: at least one point, each with a label
/// that is unique, finite coordinates, closed curves of at least 3
/// distinct points in range, and open curves by the rules of open paths
/// (FORMATS.md, `open_paths`). Throws densecorr::Error starting with the
/// landmarks' fileName and naming the point (its `where`) or the curve.
void checkMeshLandmarks(const MeshLandmarks& landmarks);

/// One side of a landmark file as the landmarks of its mesh: each landmark
/// a labelled point at its position, each closed path a closed curve, each
/// open path an open curve.
///
/// With a mesh, positions are where resolveLandmarks() places the landmarks
/// on it (a point location snapped to the surface); without one (nullptr),
/// only point locations can be given, as they are written, and a vertex or
/// face location is a densecorr::Error naming the landmark and the side.
MeshLandmarks meshLandmarksOf(
  const LandmarkFile& file, Side side, const TriangleMesh* mesh, const std::string& meshName);

/// The landmarks of one mesh as a landmark file whose source and target are
/// both them, each landmark a point: what a stage that works on that one
/// mesh (the path cutter, the evaluator's seed) reads, on either side.
LandmarkFile landmarkFileOf(const MeshLandmarks& landmarks);

/// A batch's landmark file for one target: the template's landmarks and
/// closed and open paths (the source side of `templateFile`, as they are) with each
/// one's location on the target from `target`, matched by name.
///
/// `target` is the target's densecorr landmark file, whose source
/// locations must be the template's (a file written for this pair), or the
/// target's own landmarks (a file per mesh, each a point). Either may draw
/// closed paths, which must then be the template's (each starting anywhere),
/// and open paths, which must then be the template's (in the same order).
/// The result's fileName names both files. Throws densecorr::Error naming the
/// files and the landmarks at fault: a name on one side only, a source
/// location that is not the template's, a closed or open path the template
/// lacks.
LandmarkFile pairWithTemplate(const LandmarkFile& templateFile, const LandmarkFile& target);
LandmarkFile pairWithTemplate(const LandmarkFile& templateFile, const MeshLandmarks& target);

/// readMeshLandmarks() on both files, paired by pairMeshLandmarks().
LandmarkFile readLandmarkPair(const std::string& sourceFile, const std::string& targetFile);

} // namespace densecorr

#endif
