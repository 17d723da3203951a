// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_BoundaryTransfer_h
#define densecorr_BoundaryTransfer_h

// countFlipped(): how the results below count folds.
#include "densecorr/Geometry.h"
#include "densecorr/Mesh.h"

#include <string>
#include <vector>

namespace densecorr
{

/// One flattened part: 3-D positions, planar positions, triangles and the
/// landmark at each vertex (-1 for none). The matrices are referenced, not copied.
struct FlatPart
{
  const Points& positions;    ///< #V by 3
  const Points2& uv;          ///< #V by 2
  const Triangles& triangles; ///< #F by 3, counter-clockwise, one disk
  const Indices& landmark;    ///< #V
};

/// Why both parts of a pair went onto the common disk, if they did.
enum class CommonDisk
{
  No,
  /// The pair folds on the reference's boundary where neither the repair
  /// nor the untangling undoes it, or the reference's own flattening folds;
  /// the disk folds no more.
  Folded,
  /// The reference's flattened boundary laps over itself and no opening of
  /// it leaves both parts fold-free.
  LappingBoundary,
  /// Both ways are fold-free, and the disk's map between the parts is
  /// clearly less distorted.
  LessDistorted
};

/// Why a pair went onto the common disk, in words for a warning, and what
/// the user can do; empty for CommonDisk::No.
std::string describeCommonDisk(CommonDisk why);

/// What transferBoundary did.
struct BoundaryTransferResult
{
  /// #V by 2: the moving part's new planar positions, in the reference's frame.
  Points2 uv;
  /// Empty, or (when both parts were placed anew: on a common disk, or on
  /// the reference's boundary opened into a simple polygon) #V_reference
  /// by 2: the reference part's new planar positions.
  Points2 referenceUV;
  /// Whether both parts went onto the common disk, and why.
  CommonDisk commonDisk = CommonDisk::No;
  /// Whether both parts were placed anew on the reference's boundary
  /// opened into a simple polygon.
  bool openedBoundary = false;
  /// Whether folds that the repair left were untangled.
  bool untangled = false;
  /// Boundary vertices placed on the reference boundary.
  int boundaryVertices = 0;
  /// Flipped (or degenerate) triangles after the interior solve, before and after repair.
  int flippedBeforeRepair = 0;
  int flipped = 0;
  /// Vertices the repair moved.
  int repairedVertices = 0;
  /// Tips of boundary ears (triangles with three consecutive boundary
  /// corners) that the pinned boundary flattened or folded, lifted off the
  /// reference boundary to their own height.
  int liftedEars = 0;
};

/// Places the boundary of `moving` on the planar boundary of `reference`
/// (docs/METHOD.md, stage 3): each boundary landmark on its partner, every boundary
/// vertex between two landmarks at the point of the reference's arc between
/// the same landmarks with the same fraction of 3-D arc length. The interior
/// is solved with the boundary pinned, keeping the moving part's own
/// flattened shape (least-squares reconstruction from the angles of its own
/// flattening), and folds are repaired by relaxing the vertices around them
/// (uniform convex combinations of their neighbours, in a growing region).
/// Folds that this cannot undo, as at the reflex corners of a boundary that
/// is not convex, are untangled (Garanzha et al. 2021, "Foldover-free maps
/// in 50 lines of code": the boundary pinned, the part's flattened shape
/// kept as well as the barrier allows), where the pinned boundary is a
/// simple polygon: one that laps over itself bounds no one-to-one map.
/// Where the reference's flattened boundary laps over itself (as slit,
/// spread fingers can), its turns are blended towards a circle's, by the
/// least multiple of 1/16 that makes it simple (all the way where that
/// folds), and both parts are placed anew on it, each interior solved from
/// its own flattening's angles, repaired and untangled; `referenceUV` then
/// holds the reference's.
/// Where folds remain, in the moving part or in the reference's own
/// flattening (a part whose flattening shrinks a protrusion far below the
/// rest), or where no opened boundary serves, both parts are mapped onto
/// one disk instead, if that folds less; a fold-free pair (untangled, or
/// on an opened boundary) goes there only where the disk's map between the
/// two parts is clearly less distorted (a protrusion without a landmark at
/// its tip, shrunk to nothing in both flattenings). On the disk: the reference's
/// boundary round a circle at its flattened spacing, the moving boundary on
/// it as before, both interiors by convex combinations, which cannot fold
/// on a convex boundary (only triangles with all corners on one chord of
/// the circle can be flat). The map between the parts then composes the two
/// disk maps; `referenceUV` holds the reference's disk. `flipped` tells what
/// is left.
///
/// Throws densecorr::Error naming the landmarks when the boundaries do not
/// carry the same landmarks in the same cyclic order (a mirrored order is
/// reported as a flipped correspondence); `names` (#L, optional) names them.
BoundaryTransferResult transferBoundary(
  const FlatPart& reference, const FlatPart& moving, const std::vector<std::string>& names = {});

} // namespace densecorr

#endif
