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
/// labelled positions, and closed curves through some of them.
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
  /// A closed curve: a closed path through its points, the last connecting
  /// back to the first.
  struct ClosedCurve
  {
    /// Indices into `points`, in the curve's order (at least 3).
    std::vector<int> points;
    /// Where the file gives it, for messages: `markup "rim"`.
    std::string where;
  };
  std::vector<Point> points;
  std::vector<ClosedCurve> closedCurves;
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
/// a closed curve of fewer than 3 points, a file with no landmark.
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
/// may start at another of them). The result's fileName names both files.
///
/// Throws densecorr::Error naming the file and the labels at fault when a
/// label is on one mesh only, or a closed curve has no counterpart on the
/// other mesh or names its labels in another order.
LandmarkFile pairMeshLandmarks(const MeshLandmarks& source, const MeshLandmarks& target);

/// readMeshLandmarks() on both files, paired by pairMeshLandmarks().
LandmarkFile readLandmarkPair(const std::string& sourceFile, const std::string& targetFile);

} // namespace densecorr

#endif
