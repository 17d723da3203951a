// SPDX-License-Identifier: GPL-3.0-or-later
// Progress of long work on standard error: a bar on a terminal, plain lines
// (every 10%) otherwise; and the warnings VTK filters emit.
#ifndef densecorr_app_Progress_h
#define densecorr_app_Progress_h

#include <vtkNew.h>

#include <map>
#include <string>

class vtkAlgorithm;
class vtkObject;
class vtkCallbackCommand;

namespace densecorr::app
{

class Progress
{
public:
  Progress();
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Shows `algorithm`'s progress under `label`, and its warnings.
  void watch(vtkAlgorithm* algorithm, const std::string& label);
  void show(const std::string& label, double fraction);
  /// Ends the current bar line.
  void finish();

private:
  static void onEvent(vtkObject* caller, unsigned long event, void* self, void* data);
  vtkNew<vtkCallbackCommand> callback_;
  bool terminal_;
  std::map<vtkObject*, std::string> labels_;
  std::string label_;
  int lastShown_ = -1;
};

} // namespace densecorr::app

#endif
