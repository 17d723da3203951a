// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCBoundaryTransfer
 * @brief   aligns the boundaries of each pair of flattened parts
 *
 * Stage 3 of densecorr. Source on input 0 and target on input 1, both as
 * vtkDCABFFlattener makes them. For each pair of parts (paired by their
 * landmarks), the flattening with the lower distortion (Sander L2 stretch,
 * then Linf) is kept as the reference; the other part's boundary is placed on
 * the reference boundary (boundary landmarks on their partners, the vertices
 * between two landmarks at the same fraction of 3-D arc length) and its
 * interior solved again with that boundary pinned, keeping its own flattened
 * shape; folds are repaired by local relaxation, and those that remain are
 * untangled with the boundary pinned. A reference boundary that laps over
 * itself (slit fingers that overlap in the plane) is opened into a simple
 * polygon and both parts are solved anew inside it. Where folds remain, or
 * the reference's own flattening folds, both parts are mapped onto one disk
 * instead (convex combinations, which cannot fold on it), and the map
 * composes the two; a fold-free pair goes there only where the disk's map
 * is clearly less distorted (docs/METHOD.md, stage 3).
 *
 * Outputs: the source (0) and the target (1), points moved, with field data
 * per part: `PartGaveBoundary` (1 for the reference side of its pair),
 * `PartTransferFlipped` (folded triangles left after the repair),
 * `PartTransferRepaired` (vertices the repair moved), `PartTransferLiftedEars`
 * (boundary ear tips that the pinned boundary flattened, lifted to their own
 * height), `PartTransferCommonDisk` (1 on both parts of a pair that went
 * onto a common disk: the reference's points moved too),
 * `PartTransferUntangled` (1 where the moving part's folds were untangled),
 * `PartTransferOpenedBoundary` (1 on both parts of a pair placed on an
 * opened boundary: the reference's points moved too) and `PartPartner` (the
 * paired part on the other side).
 */
#ifndef vtkDCBoundaryTransfer_h
#define vtkDCBoundaryTransfer_h

#include "DenseCorrAlignmentModule.h"
#include "vtkDCPairAlgorithm.h"

class DENSECORRALIGNMENT_EXPORT vtkDCBoundaryTransfer : public vtkDCPairAlgorithm
{
public:
  static vtkDCBoundaryTransfer* New();
  vtkTypeMacro(vtkDCBoundaryTransfer, vtkDCPairAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ReferenceType
  {
    LOWER_DISTORTION = 0,
    SOURCE = 1,
    TARGET = 2
  };
  ///@{
  /// Which flattening gives the boundary: the lower-distortion one of each
  /// pair (the method's rule, the default), or always the source's or the target's.
  vtkSetClampMacro(Reference, int, LOWER_DISTORTION, TARGET);
  vtkGetMacro(Reference, int);
  void SetReferenceToLowerDistortion() { this->SetReference(LOWER_DISTORTION); }
  void SetReferenceToSource() { this->SetReference(SOURCE); }
  void SetReferenceToTarget() { this->SetReference(TARGET); }
  ///@}

  vtkDCBoundaryTransfer(const vtkDCBoundaryTransfer&) = delete;
  void operator=(const vtkDCBoundaryTransfer&) = delete;

protected:
  vtkDCBoundaryTransfer() = default;
  ~vtkDCBoundaryTransfer() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  int Reference = LOWER_DISTORTION;
};

#endif
