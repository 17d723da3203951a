// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCMorph
 * @brief   one mesh's connectivity at the other's shape, blended
 *
 * Input: a mapping file as `densecorr map` writes it (source_to_target.vtp
 * or target_to_source.vtp, FORMATS.md). Output: the same mesh, its arrays
 * kept, each point moved to (1 - Blend) x + Blend image: at Blend 0 the mesh
 * itself, at 1 the mesh laid onto the other surface (the registered
 * template of template-based workflows). Blend is a property a ParaView
 * animation can drive.
 */
#ifndef vtkDCMorph_h
#define vtkDCMorph_h

#include "DenseCorrCorrespondenceModule.h"
#include "vtkDCAlgorithm.h"

class DENSECORRCORRESPONDENCE_EXPORT vtkDCMorph : public vtkDCAlgorithm
{
public:
  static vtkDCMorph* New();
  vtkTypeMacro(vtkDCMorph, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// How far towards the other shape, from 0 (none) to 1 (all the way, the
  /// default).
  vtkSetClampMacro(Blend, double, 0.0, 1.0);
  vtkGetMacro(Blend, double);
  ///@}

  vtkDCMorph(const vtkDCMorph&) = delete;
  void operator=(const vtkDCMorph&) = delete;

protected:
  vtkDCMorph() = default;
  ~vtkDCMorph() override = default;

  void ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector) override;

private:
  double Blend = 1.0;
};

#endif
