// SPDX-License-Identifier: GPL-3.0-or-later
// Private to the cage deformer: splitting part triangles along cage edges so
// that every piece moves affinely (the overlay of the part with its cage).
#ifndef densecorr_CageSplit_h
#define densecorr_CageSplit_h

#include "densecorr/Mesh.h"

#include <array>
#include <vector>

namespace densecorr
{

/// A planar part as the cage deformer refines it: the part's own points
/// first, then the points splitting added. Every triangle lies inside one
/// triangle of the part as it came (its origin).
struct PartRefinement
{
  Triangles triangles;
  Points2 uv;
  /// Per triangle: its origin, and the weights of its three corners on the
  /// origin's corners (row k: corner k).
  std::vector<int> origin;
  std::vector<Eigen::Matrix3d> cornerWeights;
  /// Per triangle: whether it was folded already when the part came (such a
  /// triangle is never split, and may stay folded).
  std::vector<bool> foldedBefore;
  /// Per added point: its origin triangle and weights on its corners.
  std::vector<int> pointOrigin;
  std::vector<Eigen::Vector3d> pointWeights;

  PartRefinement(const Triangles& F, const Points2& uv);
  /// Triangles of the part as it came that have been split.
  int splitCount() const;
};

/// The cage during one step: its edges inside the part (pairs of cage
/// vertices), and its vertex positions before and after the step.
struct CageStep
{
  std::vector<std::array<int, 2>> edges;
  const Points2& before;
  const Points2& after;
};

/// A point splitting added, on cage edge from -> to at ratio `ratio`: it
/// moves with that edge.
struct EdgePoint
{
  int from;
  int to;
  double ratio;
};

/// Splits the part so that none of the triangles `folding` folds in the
/// step: each is cut along the cage edges that cross it into pieces inside
/// one cage triangle each, which the step maps affinely, hence keep their
/// orientation; a neighbour that receives a point on a shared edge is split
/// there too, and cut along the cage itself when those pieces would fold.
/// `moved`: #uv by 2, every current point after the step. Returns the added
/// points (appended to part.uv), or false, leaving the part as it was, when
/// round-off leaves a piece folded or a triangle folded before is in the way.
bool splitAlongCage(PartRefinement& part, const CageStep& cage, const Points2& moved,
  const std::vector<int>& folding, std::vector<EdgePoint>& added);

} // namespace densecorr

#endif
