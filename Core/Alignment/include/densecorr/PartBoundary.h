// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_PartBoundary_h
#define densecorr_PartBoundary_h

#include "densecorr/Mesh.h"

namespace densecorr
{

/// The boundary loop of a disk part, divided into arcs at the landmarks on it.
///
/// Source and target parts are matched along their boundaries arc by arc: the
/// arc from landmark a to landmark b on one side corresponds to the arc from a
/// to b on the other, and points on them correspond by the fraction of 3-D arc
/// length (docs/METHOD.md, stage 3). In a loop each directed arc is unique: the two
/// sides of a cut are traversed in opposite directions.
struct PartBoundary
{
  /// #B part vertices in boundary order, counter-clockwise (triangles on the left).
  Indices loop;
  /// #B landmark at each loop position, -1 between landmarks.
  Indices landmark;
  /// #B loop position of the landmark that starts the arc holding each position.
  Indices arcStart;
  /// #B fraction of the arc's 3-D length from its start to each position
  /// (0 at the starting landmark).
  Eigen::VectorXd ratio;
  /// #B 3-D length of the boundary edge from each position to the next.
  Eigen::VectorXd edgeLength;

  int size() const { return static_cast<int>(loop.size()); }
  int next(int position) const { return position + 1 == size() ? 0 : position + 1; }
  /// The loop position of the landmark that ends the arc starting at `start`.
  int arcEnd(int start) const;
  /// The loop position where the arc from landmark a to landmark b starts, or -1.
  int findArc(int a, int b) const;
};

/// The boundary of a disk part with vertices V (#V by 3, 3-D positions),
/// triangles F (#F by 3) and landmark of each vertex (#V, -1 for none).
/// Throws densecorr::Error when the part is not a disk or no landmark lies on
/// its boundary (then nothing ties its boundary to its partner's).
PartBoundary partBoundary(const Points& V, const Triangles& F, const Indices& landmarkOfVertex);

/// A point on a part's boundary: on the edge from loop position `position` to
/// the next one, at fraction t in [0, 1).
struct BoundaryPoint
{
  int position = 0;
  double t = 0.0;
};

/// The point at fraction `ratio` of 3-D arc length along the arc that starts at
/// loop position `arcStart`.
BoundaryPoint pointAtRatio(const PartBoundary& boundary, int arcStart, double ratio);

} // namespace densecorr

#endif
