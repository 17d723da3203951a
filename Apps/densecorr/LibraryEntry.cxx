// SPDX-License-Identifier: GPL-3.0-or-later
// The C entry of libdensecorrApp, for hosts that load it rather than start
// the program: the Python package's densecorr.batch() (through ctypes), so
// that under `pvbatch --mpi` the batch runs in ParaView's own MPI ranks.
#include "CommandDispatch.h"
#include "Messages.h"

#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <mutex>
#include <sstream>

namespace
{
std::mutex lastFailureMutex;
std::string lastFailure;
} // namespace

extern "C"
{
  /// Runs `densecorr argv[0] argv[1] ...` in this process, as the program
  /// would (argv[0] is the command's name), and returns its exit status. The
  /// host keeps its signal handlers and, once it returns, its VTK output
  /// window; the message of a failure is printed and kept for
  /// densecorr_last_failure().
  int densecorr_run_command(int argc, const char* const* argv)
  {
    const vtkSmartPointer<vtkOutputWindow> hostWindow = vtkOutputWindow::GetInstance();
    std::ostringstream errors;
    const int status = densecorr::app::runCommand(
      {argv, argv + argc}, [] { densecorr::app::routeVTKMessages(); }, errors);
    vtkOutputWindow::SetInstance(hostWindow);
    const std::lock_guard<std::mutex> lock(lastFailureMutex);
    lastFailure = errors.str();
    std::cerr << lastFailure << std::flush;
    return status;
  }

  /// What the last densecorr_run_command() that failed said (empty when it
  /// did not fail); valid until the next call.
  const char* densecorr_last_failure()
  {
    const std::lock_guard<std::mutex> lock(lastFailureMutex);
    return lastFailure.c_str();
  }
}
