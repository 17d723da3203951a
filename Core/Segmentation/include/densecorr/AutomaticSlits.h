// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_AutomaticSlits_h
#define densecorr_AutomaticSlits_h

#include "densecorr/Landmarks.h"
#include "densecorr/SegmentedMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace densecorr
{

struct SlitOptions
{
  /// An interior landmark whose flattening shrinks the area round it below
  /// this fraction of its part's mean gets a slit. A protrusion shrinks
  /// exponentially along its length in any angle-preserving flattening, so
  /// the area scale at its tip falls by orders of magnitude where the cage
  /// folds (1e-10 at the cow's tail, 1e-24 at the bull's horns) and stays
  /// within one or two of 1 elsewhere (docs/METHOD.md, stage 1). Between
  /// the two, a slit is no help: CGAL's hand flattens its thumb to 2.5e-4
  /// without a fold, and slitting it made the map worse (ground truth
  /// 0.00556 to 0.00566); at the cow's muzzle and ears (2e-5 to 7e-5) slits
  /// made some pairs better and some worse by a few per cent.
  double areaScale = 1e-4;
  /// An interior landmark lies along the way from the slit's start to its
  /// tip when going through it is at most this fraction longer.
  double alongTolerance = 0.1;
};

/// A slit that automaticSlits() adds, and why.
struct AutomaticSlit
{
  /// Landmark indices from the start (on a cut) to the tip: an open path.
  std::vector<int> path;
  /// The area scale at the tip in the flattening it was decided on.
  double tipAreaScale = 1.0;
};

/// The open paths (slits) that keep the protrusions of `flattened` (one
/// side, cut and flattened: stages 1 and 2) from shrinking to nothing: for
/// every interior landmark whose flattening shrinks the area round it below
/// options.areaScale, most shrunk first, a path to it from the landmark on
/// its part's boundary (or at the tip of a slit added before, in the same
/// part) that is geodesically closest inside the part, through the part's
/// interior landmarks that lie along the way. No two slits into a part
/// start at one landmark, nor any at a landmark its boundary passes twice
/// (a slit's start or middle), whose order there the other mesh could not
/// be held to; and none at a landmark on no path (the mesh's own rim). The
/// rule depends on the surface, not on its tessellation, so the same
/// landmark paths serve the other side.
/// Landmark indices are those of `landmarks`, which `flattened` was cut with.
/// `unreached`, if given, gets a warning for each landmark shrunk below
/// options.areaScale that no slit can reach.
std::vector<AutomaticSlit> automaticSlits(const SegmentedMesh& flattened,
  const LandmarkFile& landmarks, const SlitOptions& options = {},
  std::vector<std::string>* unreached = nullptr);

/// Where a flattening shrinks a protrusion that no landmark marks, so that
/// no slit can open it: the point of least area scale in a connected
/// region that shrinks below the threshold and holds no landmark.
struct UnlabelledTip
{
  /// The input mesh's point (SegmentedMesh::originalPoint), -1 for a point
  /// the stages added.
  int inputPoint = -1;
  double areaScale = 1.0;
};

/// The unlabelled tips of one part of `flattened` (stages 1 and 2, its
/// planar positions stage 2's), most shrunk first: those regions of the
/// part where the area scale (as automaticSlits measures it at a landmark)
/// is below `areaScale`, holding no landmark.
std::vector<UnlabelledTip> unlabelledTips(
  const SegmentedMesh& flattened, const PartIndex& part, double areaScale);

/// "SIDE points 1294 (area scale 3.2e-08), ..." for a warning, naming the
/// most shrunk few; empty for none.
std::string describeUnlabelledTips(const std::vector<UnlabelledTip>& tips, const std::string& side);

/// `landmarks` with `slits` appended to its open paths.
LandmarkFile withSlits(const LandmarkFile& landmarks, const std::vector<AutomaticSlit>& slits);

/// The warning that says which slits were added, naming the landmarks, or
/// empty for none.
std::string describeSlits(const LandmarkFile& landmarks, const std::vector<AutomaticSlit>& slits);

/// Of the `planned` slits, those that both meshes can be cut with, for a
/// job whose cut with all of them failed: each in turn is kept when
/// `cutBoth` cuts both meshes with `landmarks`, the slits kept so far and
/// it, and left out otherwise (`cutBoth` throws densecorr::Error), with a
/// warning in `warnings` that names its landmarks and why. What `cutBoth`
/// throws without any slit, it throws (no slit is to blame).
std::vector<AutomaticSlit> slitsThatCut(const LandmarkFile& landmarks,
  const std::vector<AutomaticSlit>& planned,
  const std::function<void(const LandmarkFile&)>& cutBoth, std::vector<std::string>& warnings);

} // namespace densecorr

#endif
