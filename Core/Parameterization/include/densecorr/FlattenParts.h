// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_FlattenParts_h
#define densecorr_FlattenParts_h

#include "densecorr/ABF.h"
#include "densecorr/Distortion.h"
#include "densecorr/SegmentedMesh.h"

#include <string>
#include <vector>

namespace densecorr
{

/// One part's flattening and its distortion.
struct PartFlattening
{
  FlattenResult flat;
  Distortion distortion;
};

/// Stage 2's result for a whole segmented mesh.
struct FlattenedParts
{
  /// #V by 2: each part's flattening, in its own frame.
  Points2 uv;
  /// Per part, in part order.
  std::vector<PartFlattening> parts;
  /// #F: each triangle's stretch in its part's flattening (Distortion).
  Eigen::VectorXd faceStretchL2;
  Eigen::VectorXd faceStretchLinf;
  /// #F: 1 where the triangle is flipped in `uv` (isFlipped, Geometry.h), else 0.
  Indices flipped;
  /// Parts that did not converge or hold a protrusion, in words.
  std::vector<std::string> warnings;
};

/// Stage 2 (docs/METHOD.md): flattens every part of a segmented mesh with
/// ABF++ (flattenABF), the parts in parallel, and measures each one's
/// distortion. position: #V by 3; triangles: #F by 3; partOfTriangle: #F
/// part ids 0, 1, 2, ... (trianglesOfParts). options.progress reports the
/// whole mesh. Throws densecorr::Error naming the part.
FlattenedParts flattenParts(const Points& position, const Triangles& triangles,
  const Indices& partOfTriangle, const ABFOptions& options = {});

/// Puts `flattening` (of `mesh`'s parts) on `mesh`, as stage 3 reads it:
/// the planar positions and each part's stretch.
void applyFlattening(const FlattenedParts& flattening, SegmentedMesh& mesh);

} // namespace densecorr

#endif
