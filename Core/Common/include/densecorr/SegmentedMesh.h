// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_SegmentedMesh_h
#define densecorr_SegmentedMesh_h

#include "densecorr/Mesh.h"

#include <string>
#include <vector>

namespace densecorr
{

/// One side of the pair as it travels through stages 1-5 (docs/ARCHITECTURE.md):
/// the mesh cut into parts (stage 1), flattened part by part (stage 2) and
/// moved in the plane until each part lies on its partner (stages 3 and 4).
/// The VTK filters carry the same fields as the arrays that
/// docs/FORMATS.md, "Intermediate arrays", lists (vtkDCSchema.h).
///
/// Points are: the input's points in input order, then those the cut added,
/// then the copies made by cutting, then those the cage deformer added.
struct SegmentedMesh
{
  /// #V by 3 positions on the 3-D surface.
  Points position;
  /// #V by 2 planar positions: empty until stage 2.
  Points2 planar;
  /// #F by 3 counter-clockwise triangles.
  Triangles triangles;
  /// #F part of each triangle (0, 1, 2, ...).
  Indices partOfTriangle;
  /// #F triangle of `inputTriangles` that contains each triangle.
  Indices inputTriangleOfTriangle;
  /// #V input point of each point, -1 for points the stages added.
  Indices originalPoint;
  /// #V triangle of `inputTriangles` each point lies in, and #V by 3 its
  /// barycentric weights there (in that triangle's corner order).
  Indices inputTriangleOfPoint;
  Points inputBarycentric;
  /// #V id of the point before cutting: the copies of one seam point share it.
  Indices uncutPoint;
  /// #V landmark at each point (an index of landmarkNames), -1 elsewhere.
  Indices landmarkOfPoint;
  /// #L names of the landmarks, in the landmark file's order.
  std::vector<std::string> landmarkNames;
  /// #T by 3 triangles of the mesh that was cut: the input's own, then those
  /// of the patches that closed its holes (HoleFilling.h).
  Triangles inputTriangles;
  /// Points of the mesh that was cut: the input's, then the patches'.
  int inputPoints = 0;
  /// Points of the input itself (those beyond are the patches').
  int ownPoints = 0;
  /// The first row of inputTriangles that is a patch's (-1, or their count:
  /// none): no image may stay on a patch.
  int patchStart = -1;
  /// Per part, ABF++'s stretch (Sander's L2 and Linf): empty until stage 2.
  Eigen::VectorXd partStretchL2;
  Eigen::VectorXd partStretchLinf;

  int pointCount() const { return static_cast<int>(position.rows()); }
  int triangleCount() const { return static_cast<int>(triangles.rows()); }
};

/// The weights, in input triangle `input`, of a point with weights `weights`
/// on three cut-mesh points that lie in input triangles `cornerTriangles`
/// with weights `cornerWeights` (row k: point k): each point's weights
/// matched to the corners of `input` by point id. Where a point has weight
/// on a point that `input` lacks, `image` (the 3-D point) is projected onto
/// `input` instead, its corners taken from `positions` (rows indexed by
/// input point id).
Eigen::Vector3d carryToInputTriangle(const Triangles& inputTriangles, const Points& positions,
  int input, const Eigen::Vector3i& cornerTriangles, const Eigen::Matrix3d& cornerWeights,
  const Eigen::Vector3d& weights, const Eigen::Vector3d& image);

/// Per part, the ids of its triangles in ascending order. Throws
/// densecorr::Error naming `what` for a negative id or a part without
/// triangles (part ids must be 0, 1, 2, ...).
std::vector<std::vector<int>> trianglesOfParts(
  const Indices& partOfTriangle, const std::string& what);

/// One part of a mesh with its points renumbered in order of first use.
struct PartIndex
{
  /// #F_part by 3 local triangles.
  Triangles triangles;
  /// #V_part: the whole mesh's point id of each local point.
  std::vector<int> globalPoint;

  /// The rows of `perPoint` (one per point of the whole mesh) for this part.
  template <typename Matrix>
  Matrix gather(const Matrix& perPoint) const
  {
    Matrix local(static_cast<Eigen::Index>(globalPoint.size()), perPoint.cols());
    for (std::size_t v = 0; v < globalPoint.size(); ++v)
    {
      local.row(static_cast<Eigen::Index>(v)) = perPoint.row(globalPoint[v]);
    }
    return local;
  }
  /// Writes this part's rows back into `perPoint`.
  template <typename Matrix>
  void scatter(const Matrix& local, Matrix& perPoint) const
  {
    for (std::size_t v = 0; v < globalPoint.size(); ++v)
    {
      perPoint.row(globalPoint[v]) = local.row(static_cast<Eigen::Index>(v));
    }
  }
};

/// The part made of rows `triangles` of `whole` (a mesh of `pointCount` points).
PartIndex indexPart(const Triangles& whole, int pointCount, const std::vector<int>& triangles);

/// Every part of `whole` (a mesh of `pointCount` points), given each part's
/// rows (trianglesOfParts), in part order.
std::vector<PartIndex> indexParts(
  const Triangles& whole, int pointCount, const std::vector<std::vector<int>>& partTriangles);

/// Every part of `mesh`, in part order.
std::vector<PartIndex> indexParts(const SegmentedMesh& mesh, const std::string& what);

/// Per part, the landmarks with a point in it, ascending (for pairParts).
std::vector<std::vector<int>> partLandmarkSets(const SegmentedMesh& mesh);

} // namespace densecorr

#endif
