// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the path cutter: where traced segments meet, and rerouting
// those that meet others round them.
#ifndef densecorr_SegmentRouting_h
#define densecorr_SegmentRouting_h

#include "densecorr/GeodesicPath.h"
#include "densecorr/HalfedgeTopology.h"
#include "densecorr/Mesh.h"
#include "densecorr/PathCutter.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace densecorr
{

/// The mesh the segments are traced on (landmarks inserted as vertices).
struct TraceContext
{
  const TriangleMesh& mesh;
  const HalfedgeTopology& topology;
  const CutInput& input;
  const std::vector<int>& vertexOfLandmark;
  const std::string& meshName;
};

/// A place where a segment meets another one or itself, or passes through a
/// landmark, which FORMATS.md forbids.
struct Meeting
{
  int segment = -1;
  /// The segment met (`segment` itself when it touches itself), or -1 when
  /// it passes through `landmark` instead.
  int other = -1;
  int landmark = -1;
  Eigen::Vector3d where = Eigen::Vector3d::Zero();
  /// The segments cross there (rather than touch): no detour of either near
  /// there can part them.
  bool crossing = false;
};

/// The addresses of geodesics, for meetingsOf().
std::vector<const GeodesicPath*> pointersTo(const std::vector<GeodesicPath>& geodesics);

/// Every meeting of the traced segments (nullptr: not traced) anywhere but at
/// the landmarks they end at: first the vertices they pass through, then the
/// edges one runs along and another crosses, then the chords that cross
/// inside a triangle.
std::vector<Meeting> meetingsOf(
  const std::vector<const GeodesicPath*>& geodesics, const TraceContext& context);

/// Reroutes segments whose geodesics meet others (typically the two
/// segments out to a fingertip and back, which run up the same side of the
/// finger) so that each keeps clear of the segments placed before it:
/// replaces the geodesics that meet others (the `meetings` among them) by
/// routes that do not, where such routes exist, and returns the segments
/// replaced (none when two segments cross for real, which no detour can
/// undo).
std::vector<int> separateSegments(std::vector<GeodesicPath>& geodesics,
  const std::vector<Meeting>& meetings, const TraceContext& context,
  const std::vector<CutSegment>& segments, const GeodesicPathFinder& finder, GeodesicMethod method);

/// The route of open-path segment `s` (a slit), traced after segments 0 to
/// s - 1 (`geodesics`): the shortest that keeps a triangle's gap from them
/// where there is room, else one that does not touch them, entering no
/// triangle at another landmark. The closed paths fence it in, so it stays
/// in the part that holds its tip. None when no such route exists.
std::optional<GeodesicPath> traceOpenSegment(int s, const std::vector<GeodesicPath>& geodesics,
  const TraceContext& context, const std::vector<CutSegment>& segments,
  const GeodesicPathFinder& finder, GeodesicMethod method);

} // namespace densecorr

#endif
