// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCCorrespondenceExtractor
 * @brief   the dense correspondence of two aligned meshes, both ways, on the input meshes
 *
 * Stage 5 of densecorr (docs/METHOD.md). Input 0 is the aligned source,
 * input 1 the aligned target: each a mesh cut into parts by vtkDCPathCutter,
 * flattened by vtkDCABFFlattener and aligned by vtkDCBoundaryTransfer and
 * vtkDCCageDeformer, so that every pair of partner parts lies in one plane
 * frame (same boundary curve, coinciding interior landmarks). Arrays read:
 * cell `PartId`, `InputCellId`; point `Position3D`, `InputCellId`,
 * `InputBarycentric`, `LandmarkId`; field `LandmarkNames`, `InputTriangles`,
 * `InputPointCount`, and `HoleFillStart` when the cutter filled holes: the
 * outputs then hold the input's own points and triangles only, and an image
 * that falls on a hole patch goes to the closest point of the input's own
 * triangles round it (counted in the field array `OffPatchPointCount`).
 *
 * Parts pair up by the landmarks they hold. Each interior point of a part is
 * located in its partner's planar triangulation (a uniform grid; the closest
 * triangle when it falls outside, within OutsideTolerance), except interior
 * landmarks, which map onto their partners; each boundary point keeps its arc
 * between two landmarks and its ratio of 3-D arc length, so that both sides
 * of a cut map alike. The image is carried to the input triangle holding it
 * (densecorr::extractCorrespondence).
 *
 * Output 0 (GetSourceOutput), `source_to_target`: the source input mesh (its
 * points in input order at their 3-D positions, its triangles in FORMATS.md
 * order) with point data `TargetCellId` (vtkIdTypeArray: a triangle of the
 * target input mesh), `TargetBarycentric` (vtkDoubleArray, 3 components:
 * weights of its corners in cell order) and `TargetPoint` (vtkDoubleArray, 3
 * components: the image on the target surface). Output 1 (GetTargetOutput),
 * `target_to_source`: the same for the target with `SourceCellId`,
 * `SourceBarycentric`, `SourcePoint`. An input point that no triangle uses
 * has no image: cell id -1, zero weights, point (0, 0, 0).
 *
 * Field data of each output, for its direction, counted over all points of
 * the aligned mesh (seam copies included): `LocatedPointCount`,
 * `LandmarkPointCount` (interior landmarks), `ClosestPointCount` (outside the
 * partner part, given its closest triangle), `BoundaryPointCount`
 * (vtkIdTypeArray, 1 value each), and `MaxOutsideDistance` (vtkDoubleArray:
 * the largest distance of a closest-triangle point from its partner part,
 * over that part's planar bounding-box diagonal).
 */
#ifndef vtkDCCorrespondenceExtractor_h
#define vtkDCCorrespondenceExtractor_h

#include "DenseCorrCorrespondenceModule.h"
#include "vtkDCPairAlgorithm.h"

class DENSECORRCORRESPONDENCE_EXPORT vtkDCCorrespondenceExtractor : public vtkDCPairAlgorithm
{
public:
  static vtkDCCorrespondenceExtractor* New();
  vtkTypeMacro(vtkDCCorrespondenceExtractor, vtkDCPairAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// How far outside its partner part an interior point may fall, relative
  /// to the part's planar bounding-box diagonal, before the update fails for
  /// parts that are not aligned (default 0.01). Points within it go to the
  /// closest triangle.
  vtkSetClampMacro(OutsideTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(OutsideTolerance, double);
  ///@}

  vtkDCCorrespondenceExtractor(const vtkDCCorrespondenceExtractor&) = delete;
  void operator=(const vtkDCCorrespondenceExtractor&) = delete;

protected:
  vtkDCCorrespondenceExtractor() = default;
  ~vtkDCCorrespondenceExtractor() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  double OutsideTolerance = 0.01;
};

#endif
