// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * @class   vtkDCAlgorithm
 * @brief   base of densecorr's filters: Core errors become failed updates
 *
 * A densecorr filter implements ExecuteData(); any densecorr::Error it throws
 * is reported through vtkErrorMacro, kept as LastError for applications and
 * scripts, and makes RequestData fail, leaving the outputs empty.
 *
 * Cancelling: AbortExecuteOn() during an update (ParaView's abort, or a
 * script's progress observer) stops the filter within a fraction of a
 * second. The Core progress callbacks that ProgressRange() makes, and
 * CheckAbortOrThrow() between a filter's steps, throw densecorr::Cancelled
 * once GetAbortExecute() is set; RequestData then leaves the outputs empty,
 * sets LastError to "<class>: cancelled by the user" (and
 * GetLastUpdateCancelled()) and returns without an error message (a failed
 * request would make the executive print one), as aborted VTK filters do.
 * VTK 9.2 keeps even an aborted output up to date: call Modified() to run
 * it again (ParaView's Apply does). (GetAbortExecute(), not VTK 9.3's
 * CheckAbort(), so that this builds with VTK 9.1 too.)
 */
#ifndef vtkDCAlgorithm_h
#define vtkDCAlgorithm_h

#include "DenseCorrCommonModule.h"

#include <vtkPolyDataAlgorithm.h>

#include <functional>
#include <string>
#include <vector>

class DENSECORRCOMMON_EXPORT vtkDCAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkDCAlgorithm, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The message of the last failed update; empty after a successful one.
  const char* GetLastError() const { return this->LastError.c_str(); }

  /// Whether the last update stopped because it was cancelled (AbortExecuteOn()).
  bool GetLastUpdateCancelled() const { return this->LastUpdateCancelled; }

  ///@{
  /// The warnings of the last update, in order: what the user should know
  /// that did not stop it, as plain text. Each is also a WarningEvent whose
  /// call data is that text (a char*), or, without an observer, a
  /// vtkWarningMacro message. GetWarning() of an index out of range is "".
  int GetNumberOfWarnings() const;
  const char* GetWarning(int i) const;
  ///@}

  vtkDCAlgorithm(const vtkDCAlgorithm&) = delete;
  void operator=(const vtkDCAlgorithm&) = delete;

protected:
  vtkDCAlgorithm() = default;
  ~vtkDCAlgorithm() override = default;

  /// Declares an input port that takes landmarks as data (FORMATS.md,
  /// "Landmarks as VTK data"): any data set, and nothing connected allowed.
  static int FillLandmarkPortInformation(vtkInformation* info);

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) final;

  /// The filter's work; throws densecorr::Error on bad input.
  virtual void ExecuteData(
    vtkInformationVector** inputVector, vtkInformationVector* outputVector) = 0;

  /// A progress callback for Core that reports [0, 1] as [start, end] of
  /// this filter's progress, then throws densecorr::Cancelled if the update
  /// was aborted. Call it on the thread that runs the update only.
  std::function<void(double)> ProgressRange(double start, double end);

  /// Throws densecorr::Cancelled if the update was aborted (AbortExecuteOn()):
  /// call it between a filter's steps.
  void CheckAbortOrThrow();

  /// Records a warning of this update and reports it (GetWarning()).
  void Warn(const std::string& text);

private:
  std::string LastError;
  std::vector<std::string> Warnings;
  bool LastUpdateCancelled = false;
};

#endif
