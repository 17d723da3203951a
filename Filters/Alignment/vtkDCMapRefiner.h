// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCMapRefiner
 * @brief   lowers the isometric distortion of each aligned source part's map, fold-free
 *
 * Stage 4b of densecorr, between vtkDCCageDeformer and
 * vtkDCCorrespondenceExtractor: source on input 0 and target on input 1,
 * aligned. In each pair of parts, the source part's interior vertices move
 * over the target part's flattening to lower the symmetric Dirichlet energy
 * of the map from the source surface to the target surface (see
 * densecorr::refineMap); boundary vertices and landmarks stay where the
 * alignment put them, so the map stays continuous across seams and exact
 * at the landmarks, and no planar triangle is ever inverted, so the map
 * stays bijective. Parts that arrive folded pass through unchanged, with a
 * warning.
 *
 * Outputs: the source (0) with its points moved and the target (1) as it
 * came. The source gets cell arrays `MapEnergy`, `MapLogAreaScale` and
 * `MapConformalDistortion` (the map's distortion per source triangle after
 * refinement) and, per source part, the field arrays `PartRefined`,
 * `PartRefinementIterations`, `PartRefinementSeconds` and the map's
 * `PartMapEnergy`, `PartMapAreaDistortion` and `PartMapConformalDistortion`
 * (area-weighted means), each with a `Before` and an `After` suffix.
 */
#ifndef vtkDCMapRefiner_h
#define vtkDCMapRefiner_h

#include "DenseCorrAlignmentModule.h"
#include "vtkDCPairAlgorithm.h"

class DENSECORRALIGNMENT_EXPORT vtkDCMapRefiner : public vtkDCPairAlgorithm
{
public:
  static vtkDCMapRefiner* New();
  vtkTypeMacro(vtkDCMapRefiner, vtkDCPairAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Most Newton steps per part (default 20).
  vtkSetClampMacro(MaximumIterations, int, 1, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// A part stops once a step lowers its energy by less than this fraction
  /// of what it has above an isometry's, 4 per unit area (default 0.01).
  vtkSetClampMacro(RelativeDecrease, double, 0.0, 1.0);
  vtkGetMacro(RelativeDecrease, double);
  ///@}

  vtkDCMapRefiner(const vtkDCMapRefiner&) = delete;
  void operator=(const vtkDCMapRefiner&) = delete;

protected:
  vtkDCMapRefiner() = default;
  ~vtkDCMapRefiner() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  int MaximumIterations = 20;
  double RelativeDecrease = 0.01;
};

#endif
