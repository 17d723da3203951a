// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_CorrespondenceMap_h
#define densecorr_CorrespondenceMap_h

#include "densecorr/Mesh.h"
#include "densecorr/PartPairing.h"
#include "densecorr/SegmentedMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace densecorr
{

/// How a point found its image.
enum class MappingRule
{
  /// Used by no triangle: no image.
  Unmapped,
  /// Interior point, inside a triangle of the partner part.
  Located,
  /// Interior landmark: onto the same landmark of the partner part.
  Landmark,
  /// Interior point outside the partner part: its closest triangle.
  Closest,
  /// Boundary point: same arc, same ratio of 3-D arc length.
  Boundary
};

/// Where each cut-mesh point of one side lands on the other side.
struct PointMap
{
  /// #V triangle of the other side's cut mesh holding the image (-1 when unmapped).
  Indices cutTriangle;
  /// #V by 3 weights of its corners (non-negative, summing to 1; 0 when unmapped).
  Points cutBarycentric;
  /// #V triangle of the other side's input mesh holding the image (-1 when unmapped).
  Indices inputTriangle;
  /// #V by 3 weights of its corners in cell order (non-negative, summing to 1;
  /// 0 when unmapped).
  Points inputBarycentric;
  /// #V by 3 image on the other side's 3-D surface (0 when unmapped).
  Points point;
  /// #V the rule that gave each image.
  std::vector<MappingRule> rule;

  int locatedCount = 0;
  int landmarkCount = 0;
  int closestCount = 0;
  int boundaryCount = 0;
  /// Images that fell on a hole patch of the other side and went to the
  /// closest point of its own triangles.
  int offPatchCount = 0;
  /// The largest distance of a Closest point from the partner part, over the
  /// diagonal of that part's planar bounding box (0 when none).
  double maxOutsideDistance = 0.0;
};

/// Both directions of the dense correspondence.
struct Correspondence
{
  PointMap sourceToTarget;
  PointMap targetToSource;
  /// Points that fell outside their partner parts farther than round-off (a
  /// fold the alignment left and reported), in words.
  std::vector<std::string> warnings;
};

struct CorrespondenceOptions
{
  /// An interior point farther than this outside its partner part, relative
  /// to the part's planar bounding-box diagonal, is an error: the parts are
  /// not aligned. Round-off and boundary chords that cut a reflex corner of
  /// the partner stay far below the default; infinity turns the check off.
  double outsideTolerance = 1e-2;
  /// Landmark names for messages (LandmarkId indexes them); numbers when empty.
  std::vector<std::string> landmarkNames;
  /// Called with the fraction done, in [0, 1].
  std::function<void(double)> progress;
};

/// The dense correspondence of two aligned meshes (docs/METHOD.md, stage 5), for
/// every point of every part, both ways.
///
/// Interior points of a part are located in the partner part's planar
/// triangulation (PlanarLocator): their image has the same barycentric
/// weights in the containing triangle, or in the closest one when the point
/// falls outside. Interior landmarks map onto their partners exactly (after
/// the cage deformer they coincide in the plane, but where the partner's
/// flattening folds over, location alone could pick another layer).
/// Boundary points instead keep their arc (between the same
/// two landmarks, in the same direction) and their ratio of 3-D arc length
/// along it: a point of the partner's boundary edge, the same from both sides
/// of a cut, so that the map is continuous across cuts whatever the planar
/// positions. A part whose boundary holds one landmark has one arc, the whole
/// loop from that landmark back to it.
///
/// An image on a cut triangle is carried to the input triangle that contains
/// it through the corners' input locations (their weights, matched to that
/// triangle's corners by point id); a corner located in a triangle that does
/// not share the point is projected instead.
///
/// pairing: source part -> target part and back (pairParts). Throws
/// densecorr::Error naming the side and part when the arrays disagree in
/// size or range, the pairing does not match the parts, a part is not a disk
/// or has no landmark on its boundary, an arc has no partner, or a point lies
/// farther than options.outsideTolerance outside its partner part.
Correspondence extractCorrespondence(const SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const CorrespondenceOptions& options = {});

} // namespace densecorr

#endif
