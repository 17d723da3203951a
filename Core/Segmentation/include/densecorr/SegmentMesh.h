// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_SegmentMesh_h
#define densecorr_SegmentMesh_h

#include "densecorr/PathCutter.h"
#include "densecorr/SegmentedMesh.h"

#include <string>
#include <vector>

namespace densecorr
{

struct SegmentOptions
{
  /// How the paths are found, which parts are allowed, snapping, progress.
  CutOptions cut;
  /// Close the mesh's holes before cutting (meshToCut), so that the paths
  /// cut it into disks.
  bool fillHoles = true;
};

/// Stage 1's result: the segmented mesh and what the cut found on the way.
struct Segmentation
{
  SegmentedMesh mesh;
  /// Per part, its landmarks and topology.
  std::vector<CutPart> parts;
  /// The geodesics that were cut along.
  std::vector<CutSegment> segments;
  /// Boundary edges round each hole closed (fillHoles).
  std::vector<int> holeEdges;
  /// Things the user should know that did not stop the cut: components left
  /// out, holes filled, detours.
  std::vector<std::string> warnings;
};

/// Stage 1 (docs/METHOD.md): cuts `mesh` along the closed paths of `input`
/// (makeCutInput) into parts, after leaving out components without a
/// landmark and closing holes (meshToCut), and carries every point and
/// triangle back to the input (SegmentedMesh). `meshName` is used in
/// messages. Throws densecorr::Error as cutAlongPaths does.
Segmentation segmentMesh(const TriangleMesh& mesh, const CutInput& input,
  const SegmentOptions& options = {}, const std::string& meshName = "mesh");

} // namespace densecorr

#endif
