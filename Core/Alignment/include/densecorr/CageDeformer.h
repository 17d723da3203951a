// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_CageDeformer_h
#define densecorr_CageDeformer_h

#include "densecorr/Mesh.h"

#include <functional>

namespace densecorr
{

struct CageOptions
{
  /// Most steps the landmarks may take; the motion gives up (and says so in
  /// CageResult::converged) rather than loop forever on a blocked motion.
  int maxSteps = 2000;
  /// Called with the fraction of the motion done, in [0, 1].
  std::function<void(double)> progress;
};

struct CageResult
{
  /// #V' by 2: the part's new planar positions: its own #V points, then the
  /// #V' - #V points that splitting added.
  Points2 uv;
  /// #F' by 3 counter-clockwise triangles: the part's own, except that each
  /// split triangle is replaced by its pieces (the first in its row, the
  /// others appended).
  Triangles triangles;
  /// #F' the part triangle that holds each triangle.
  Indices triangleOrigin;
  /// #V' - #V: the part triangle holding each added point, and (#V' - #V by
  /// 3) its weights on that triangle's corners: the same before and after
  /// the deformation and on the part's 3-D surface.
  Indices pointOrigin;
  Points pointWeights;
  /// Part triangles split along cage edges.
  int splitTriangles = 0;
  /// Cage of the final step: its vertices (boundary and landmarks, plus any
  /// Steiner vertices) and triangles.
  int cageVertices = 0;
  int cageSteinerVertices = 0;
  int cageTriangles = 0;
  /// Steps taken, and how many times a step had to be shortened.
  int steps = 0;
  int shortenedSteps = 0;
  /// Largest distance from an interior landmark to its target, before and after.
  double residualBefore = 0.0;
  double residualAfter = 0.0;
  /// Part triangles with non-positive signed area after the deformation, and
  /// the vertices a local relaxation moved to undo folds a blocked motion left.
  int flipped = 0;
  int repairedVertices = 0;
  /// Whether the landmarks reached their targets without any fold.
  bool converged = false;
};

/// Moves a flattened part so that its interior landmarks land exactly on
/// their targets (docs/METHOD.md, stage 4), with a fold-over-free cage.
///
/// The cage is a constrained Delaunay triangulation of the part's boundary
/// polygon (every boundary vertex, kept fixed) and of its interior landmarks,
/// so every vertex of the part lies in a cage triangle. The landmarks travel
/// from their positions to their targets along paths inside the polygon, in
/// steps; in each step the cage keeps its connectivity and every part vertex
/// moves with the barycentric coordinates of its cage triangle, and a step is
/// taken only when no cage triangle and no part triangle folds, otherwise it
/// is halved. Between steps the cage is triangulated anew at the new
/// positions, so it needs no Steiner vertices. A part triangle whose corners
/// lie in different cage triangles does not move affinely and can fold (the
/// paper's section 5.2); where a shortened step still folds one, it is split
/// along the cage edges that cross it (the overlay of part and cage), so
/// that each piece lies in one cage triangle, moves affinely and keeps its
/// orientation, and the step goes on. The result is a composition of
/// orientation-preserving piecewise-affine maps, and no part triangle folds;
/// the split triangles come back as pieces with new points (see CageResult).
/// Only if round-off defeats a split is the motion finished guarding the
/// cage alone and the folds relaxed away locally with the boundary and
/// landmarks held; `flipped` counts what is left.
///
/// F: #F by 3 counter-clockwise triangles; uv: #V by 2, unfolded;
/// boundary: the part's boundary loop, counter-clockwise; landmarks: #L
/// interior vertex ids; targets: #L by 2 their destinations, inside the
/// boundary polygon; one in the sliver just outside it (where the partner's
/// boundary bulges between this one's vertices) is drawn to the closest point
/// inside, and the residual tells by how much. Throws densecorr::Error when
/// a target lies farther outside (a twentieth of the polygon's size) or two
/// landmarks share a target.
CageResult deformByCage(const Triangles& F, const Points2& uv, const Indices& boundary,
  const Indices& landmarks, const Points2& targets, const CageOptions& options = {});

} // namespace densecorr

#endif
