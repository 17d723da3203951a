// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_TransferBoundaries_h
#define densecorr_TransferBoundaries_h

#include "densecorr/PartPairing.h"
#include "densecorr/SegmentedMesh.h"

#include <functional>
#include <string>
#include <vector>

namespace densecorr
{

/// Which flattening of a pair of parts keeps its boundary.
enum class ReferenceRule
{
  /// The one with the lower L2 stretch (then the lower Linf stretch).
  LowerDistortion,
  Source,
  Target
};

/// What the boundary transfer did to the parts of one side.
struct BoundaryTransferTable
{
  explicit BoundaryTransferTable(int parts = 0);
  /// Per part: 1 where its flattening was the reference of its pair.
  Indices gaveBoundary;
  /// Per part (the moving one of its pair): triangles left folded, vertices
  /// the fold repair moved, boundary ears lifted (BoundaryTransferResult).
  Indices flipped;
  Indices repaired;
  Indices liftedEars;
  /// Per part: 1 where both parts of its pair went onto one disk.
  Indices commonDisk;
  /// Per part (the moving one of its pair): 1 where folds that the repair
  /// left were untangled.
  Indices untangled;
  /// Per part: 1 where both parts of its pair were placed anew on the
  /// reference's boundary opened into a simple polygon (it lapped over
  /// itself).
  Indices openedBoundary;
  /// Per part: its partner on the other side.
  Indices partner;
};

struct TransferBoundariesResult
{
  BoundaryTransferTable source;
  BoundaryTransferTable target;
  /// Pairs left with folds, in words.
  std::vector<std::string> warnings;
};

/// Stage 3 (docs/METHOD.md): for every pair of parts (pairing), keeps the
/// flattening that `rule` picks (by the parts' partStretchL2/Linf) and
/// places the other part's boundary on it (transferBoundary), the pairs in
/// parallel; source.planar and target.planar are updated in place.
/// `progress` reports the pairs done. Throws densecorr::Error naming the
/// parts.
TransferBoundariesResult transferBoundaries(SegmentedMesh& source, SegmentedMesh& target,
  const PartPairing& pairing, ReferenceRule rule = ReferenceRule::LowerDistortion,
  const std::function<void(double)>& progress = {});

} // namespace densecorr

#endif
