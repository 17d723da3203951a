// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCPairAlgorithm
 * @brief   base of densecorr's two-mesh filters: source and target in and out
 *
 * The source goes on input port 0 and the target on port 1; the source comes
 * out on output 0 and the target on output 1 (docs/ARCHITECTURE.md).
 */
#ifndef vtkDCPairAlgorithm_h
#define vtkDCPairAlgorithm_h

#include "DenseCorrCommonModule.h"
#include "vtkDCAlgorithm.h"

class vtkAlgorithmOutput;
class vtkPolyData;

class DENSECORRCOMMON_EXPORT vtkDCPairAlgorithm : public vtkDCAlgorithm
{
public:
  vtkTypeMacro(vtkDCPairAlgorithm, vtkDCAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The source mesh (input port 0) and the target mesh (input port 1).
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkPolyData* mesh);
  void SetTargetData(vtkPolyData* mesh);
  ///@}

  ///@{
  /// The source (output 0) and the target (output 1).
  vtkPolyData* GetSourceOutput();
  vtkPolyData* GetTargetOutput();
  ///@}

  vtkDCPairAlgorithm(const vtkDCPairAlgorithm&) = delete;
  void operator=(const vtkDCPairAlgorithm&) = delete;

protected:
  vtkDCPairAlgorithm();
  ~vtkDCPairAlgorithm() override = default;
};

#endif
