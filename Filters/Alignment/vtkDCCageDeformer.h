// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCCageDeformer
 * @brief   moves each flattened source part so its interior landmarks meet the target's
 *
 * Stage 4 of densecorr. Source on input 0 and target on input 1, with their
 * boundaries aligned (vtkDCBoundaryTransfer). In each pair of parts, the
 * landmarks that lie inside both parts are interior landmarks; parts without
 * any pass through unchanged. The cage, a constrained Delaunay triangulation
 * of the source part's boundary polygon and its interior landmarks, carries
 * the landmarks to their target positions in steps that never fold a cage
 * triangle or a part triangle (see densecorr::deformByCage), so the boundary
 * stays fixed and every interior landmark lands on its partner. A part
 * triangle that lies across cage edges and would fold is split along them,
 * so that each piece moves affinely.
 *
 * Outputs: the source (0) with its points moved and the target (1) as it
 * came. Where triangles were split, the source's cell holds the first piece
 * and the other pieces are appended, with the cell's data; the points the
 * split added are appended after the source's own, with every point array
 * interpolated at their place in the cell (Position3D among them), and, as
 * for the points the path cutter adds, `OriginalPointId` and `LandmarkId`
 * -1, an `UncutPointId` of their own and `InputCellId` /
 * `InputBarycentric` their location on the input mesh. Field data per
 * source part: `PartInteriorLandmarks`, the cage size `PartCageVertices`,
 * `PartCageTriangles` and `PartCageSteinerVertices` (always 0: the cage is
 * triangulated anew between steps and needs none), `PartCageSplitTriangles`
 * and `PartCageSplitPoints` (part triangles split, points added),
 * `PartCageSteps`, `PartLandmarkResidualBefore`, `PartLandmarkResidualAfter`
 * (largest distance to the target, in the plane), `PartCageFlipped` and
 * `PartCageConverged`.
 */
#ifndef vtkDCCageDeformer_h
#define vtkDCCageDeformer_h

#include "DenseCorrAlignmentModule.h"
#include "vtkDCPairAlgorithm.h"

class DENSECORRALIGNMENT_EXPORT vtkDCCageDeformer : public vtkDCPairAlgorithm
{
public:
  static vtkDCCageDeformer* New();
  vtkTypeMacro(vtkDCCageDeformer, vtkDCPairAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Most steps the landmarks of one part may take (default 2000).
  vtkSetClampMacro(MaximumSteps, int, 1, 1000000);
  vtkGetMacro(MaximumSteps, int);
  ///@}

  vtkDCCageDeformer(const vtkDCCageDeformer&) = delete;
  void operator=(const vtkDCCageDeformer&) = delete;

protected:
  vtkDCCageDeformer() = default;
  ~vtkDCCageDeformer() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  int MaximumSteps = 2000;
};

#endif
