// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCABFFlattener
 * @brief   flattens every part of a segmented mesh with ABF++
 *
 * Stage 2 of densecorr. Each part (cell array `PartId`, as vtkDCPathCutter
 * makes it; a mesh without it is one part) must be a topological disk; it is
 * flattened on its own with ABF++ (free boundary) and the angle-based
 * least-squares reconstruction, falling back to LSCM, and saying so, when
 * ABF++ does not converge or folds.
 *
 * The output is the input mesh with the same points in the same order and
 * the same cells, but points at their planar positions (u, v, 0), scaled so
 * that each part's planar area equals its 3-D area. Arrays:
 * - point data `Position3D` (the 3-D points) plus the input's point data;
 * - cell data `StretchL2`, `StretchLinf` (Sander et al. 2001, 1 for an
 *   isometry) and `Flipped` (1 for a negatively oriented planar triangle),
 *   plus the input's cell data;
 * - field data, one tuple per part: `PartStretchL2`, `PartStretchLinf`,
 *   `PartAngleErrorMean`, `PartAngleErrorMax` (radians), `PartFlipped`,
 *   `PartDegenerate`, `PartIterations`, `PartConverged`, `PartSeconds`,
 *   `PartMethod` ("ABF++" or "LSCM") and `PartNote` (what happened, in words).
 */
#ifndef vtkDCABFFlattener_h
#define vtkDCABFFlattener_h

#include "DenseCorrParameterizationModule.h"
#include "vtkDCAlgorithm.h"

class DENSECORRPARAMETERIZATION_EXPORT vtkDCABFFlattener : public vtkDCAlgorithm
{
public:
  static vtkDCABFFlattener* New();
  vtkTypeMacro(vtkDCABFFlattener, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Newton iterations of ABF++ at most (default 20). With 0 no part
  /// converges: each is the reconstruction of its initial angles or LSCM's
  /// flattening, whichever stretches less.
  vtkSetClampMacro(MaximumIterations, int, 0, 1000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Smallest and largest optimal angle ABF++ aims at, in degrees (defaults
  /// 1 and 179): keeps needle triangles from dominating the energy.
  vtkSetClampMacro(MinimumAngle, double, 0.0, 60.0);
  vtkGetMacro(MinimumAngle, double);
  vtkSetClampMacro(MaximumAngle, double, 60.0, 180.0);
  vtkGetMacro(MaximumAngle, double);
  ///@}

  vtkDCABFFlattener(const vtkDCABFFlattener&) = delete;
  void operator=(const vtkDCABFFlattener&) = delete;

protected:
  vtkDCABFFlattener() = default;
  ~vtkDCABFFlattener() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  int MaximumIterations = 20;
  double MinimumAngle = 1.0;
  double MaximumAngle = 179.0;
};

#endif
