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

#include <atomic>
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

  /// A progress callback for Core that reports [0, 1] as [start, end] of
  /// this filter's progress, then throws densecorr::Cancelled if the update
  /// was aborted. Call it on the thread that runs the update only.
  std::function<void(double)> ProgressRange(double start, double end);

  /// Throws densecorr::Cancelled if the update was aborted (AbortExecuteOn()):
  /// call it between a filter's steps.
  void CheckAbortOrThrow();

  /// For densecorr::parallelFor over parts: progress of the parts as they
  /// run, reported on the thread that runs the update. Each task reports its
  /// part's fraction done with Part(p) (a Core progress callback, safe on any
  /// thread: it throws densecorr::Cancelled once the loop is stopping); Poll()
  /// and Finished() are parallelFor's `poll` and `finished`, which report
  /// [start, end] of this filter's progress and throw densecorr::Cancelled
  /// once the update was aborted.
  class PartProgress
  {
  public:
    PartProgress(vtkDCAlgorithm* filter, int parts, double start = 0.0, double end = 1.0);
    std::function<void(double)> Part(int p);
    std::function<void()> Poll();
    std::function<void(int)> Finished();

  private:
    void Report();
    vtkDCAlgorithm* Filter;
    double Start;
    double End;
    std::vector<std::atomic<double>> Fractions;
    int Ended = 0;
  };

private:
  std::string LastError;
  bool LastUpdateCancelled = false;
};

#endif
