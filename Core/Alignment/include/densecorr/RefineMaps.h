// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_RefineMaps_h
#define densecorr_RefineMaps_h

#include "densecorr/MapRefinement.h"
#include "densecorr/PartPairing.h"
#include "densecorr/SegmentedMesh.h"

#include <string>
#include <vector>

namespace densecorr
{

/// What the refinement did to one source part.
struct PartRefinement
{
  /// Whether it moved (false: `skipped` says why).
  bool refined = false;
  std::string skipped;
  int iterations = 0;
  double seconds = 0.0;
  MapDistortion before;
  MapDistortion after;
};

struct RefineMapsResult
{
  /// Per source part.
  std::vector<PartRefinement> parts;
  /// Per source triangle, the map's distortion before and after (triangles
  /// of parts that were not refined are the same in both).
  TriangleDistortion before;
  TriangleDistortion after;
  /// Parts left unrefined because of folds, in words.
  std::vector<std::string> warnings;
};

/// The low-distortion refinement stage (docs/METHOD.md), between the cage
/// deformer and the extractor: refines each source part's map onto its
/// partner (refineMap), the pairs in parallel. source.planar is updated in
/// place; the boundaries and landmarks stay where stages 3 and 4 put them,
/// so the map stays continuous across seams and exact at the landmarks.
/// options.progress reports the whole mesh. Throws densecorr::Error naming
/// the part.
RefineMapsResult refineMaps(SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const MapRefinementOptions& options = {});

} // namespace densecorr

#endif
