// SPDX-License-Identifier: GPL-3.0-or-later
#include "Progress.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace densecorr::app
{

Progress::Progress()
  : terminal_(isatty(fileno(stderr)) != 0)
{
  callback_->SetClientData(this);
  callback_->SetCallback(&Progress::onEvent);
}

Progress::~Progress()
{
  finish();
}

void Progress::watch(vtkAlgorithm* algorithm, const std::string& label)
{
  labels_[algorithm] = label;
  algorithm->AddObserver(vtkCommand::ProgressEvent, callback_);
  // Observed warnings and errors bypass VTK's output window; errors are
  // reported by the commands from the filter's LastError.
  algorithm->AddObserver(vtkCommand::WarningEvent, callback_);
  algorithm->AddObserver(vtkCommand::ErrorEvent, callback_);
  // The executive repeats a failure as a generic error of its own.
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback_);
}

void Progress::onEvent(vtkObject* caller, unsigned long event, void* self, void* data)
{
  auto* progress = static_cast<Progress*>(self);
  if (event == vtkCommand::ProgressEvent)
  {
    progress->show(progress->labels_[caller], *static_cast<double*>(data));
  }
  else if (event == vtkCommand::WarningEvent && data)
  {
    progress->finish();
    // densecorr's filters give the warning's own text (vtkDCAlgorithm::Warn).
    std::cerr << "densecorr: warning: " << static_cast<const char*>(data) << std::endl;
  }
}

void Progress::show(const std::string& label, double fraction)
{
  const int percent = static_cast<int>(100.0 * fraction + 0.5);
  if (label != label_)
  {
    finish();
    label_ = label;
  }
  if (terminal_)
  {
    if (percent == lastShown_)
    {
      return;
    }
    const int width = 30;
    const int filled = width * percent / 100;
    std::cerr << "\r" << label << " [" << std::string(filled, '#')
              << std::string(width - filled, ' ') << "] " << percent << "%" << std::flush;
  }
  else
  {
    if (percent / 10 == lastShown_ / 10 && lastShown_ >= 0)
    {
      return;
    }
    std::cerr << label << ": " << percent << "%" << std::endl;
  }
  lastShown_ = percent;
}

void Progress::finish()
{
  if (terminal_ && lastShown_ >= 0)
  {
    std::cerr << std::endl;
  }
  lastShown_ = -1;
  label_.clear();
}

} // namespace densecorr::app
