// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_DeformByCages_h
#define densecorr_DeformByCages_h

#include "densecorr/CageDeformer.h"
#include "densecorr/PartPairing.h"
#include "densecorr/SegmentedMesh.h"

#include <string>
#include <vector>

namespace densecorr
{

/// What the cage deformer did to each source part (CageResult).
struct CageTable
{
  explicit CageTable(int parts = 0);
  Indices interiorLandmarks;
  Indices cageVertices;
  Indices cageTriangles;
  Indices cageSteinerVertices;
  Indices splitTriangles;
  /// Points that splitting added to the part.
  Indices splitPoints;
  Indices steps;
  Indices flipped;
  /// 1 where the landmarks reached their targets without a fold (also where
  /// the part has no interior landmark).
  Indices converged;
  Eigen::VectorXd residualBefore;
  Eigen::VectorXd residualAfter;
};

/// How splitting changed the source's points and triangles, for whoever
/// carries data of its own on them (a filter's other arrays).
struct CageSplits
{
  /// #V_added: the triangle (of the mesh before splitting) holding each
  /// added point, and #V_added by 3 its weights on that triangle's corners;
  /// the added points follow the mesh's own.
  Indices addedPointTriangle;
  Points addedPointWeights;
  /// #F after splitting: the triangle before splitting that holds each one
  /// (the first piece of a split triangle keeps its row; the others follow).
  Indices triangleOrigin;

  bool empty() const { return addedPointTriangle.size() == 0; }
};

struct DeformByCagesResult
{
  CageTable table;
  CageSplits splits;
  /// Parts the cage could not carry without folds, in words.
  std::vector<std::string> warnings;
};

/// Stage 4 (docs/METHOD.md): moves every source part that has landmarks in
/// its interior so that they land exactly on their partners in the target
/// part's flattening (deformByCage). source.planar is updated in place; where
/// a part's triangles were split along the cage, the added points and
/// triangles are appended to `source` with every field carried (points at
/// their place in the triangle they split, on the 3-D surface and on the
/// input mesh). options.progress reports the whole mesh. Throws
/// densecorr::Error naming the part, or the landmark that is inside a part
/// on one side and on the paths on the other.
DeformByCagesResult deformByCages(SegmentedMesh& source, const SegmentedMesh& target,
  const PartPairing& pairing, const CageOptions& options = {});

} // namespace densecorr

#endif
