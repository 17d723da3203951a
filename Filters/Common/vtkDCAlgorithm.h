// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCAlgorithm
 * @brief   base of densecorr's filters: Core errors become failed updates
 *
 * A densecorr filter implements ExecuteData(); any densecorr::Error it throws
 * is reported through vtkErrorMacro, kept as LastError for applications and
 * scripts, and makes RequestData fail, leaving the outputs empty.
 */
#ifndef vtkDCAlgorithm_h
#define vtkDCAlgorithm_h

#include "DenseCorrCommonModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <functional>
#include <string>

class DENSECORRCOMMON_EXPORT vtkDCAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDCAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The message of the last failed update; empty after a successful one.
  const char* GetLastError() const { return this->LastError.c_str(); }

  vtkDCAlgorithm(const vtkDCAlgorithm&) = delete;
  void operator=(const vtkDCAlgorithm&) = delete;

protected:
  vtkDCAlgorithm() = default;
  ~vtkDCAlgorithm() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) final;

  /// The filter's work; throws densecorr::Error on bad input.
  virtual void ExecuteData(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector) = 0;

  /// A progress callback for Core that reports [0, 1] as [start, end] of this filter's progress.
  std::function<void(double)> ProgressRange(double start, double end);

private:
  std::string LastError;
};

#endif
