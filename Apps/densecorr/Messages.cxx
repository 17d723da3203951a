// SPDX-License-Identifier: GPL-3.0-or-later
#include "Messages.h"

#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <iostream>
#include <mutex>

namespace densecorr::app
{

namespace
{
std::mutex lastErrorMutex;
std::string lastError;

class DenseCorrOutputWindow : public vtkOutputWindow
{
public:
  static DenseCorrOutputWindow* New();
  vtkTypeMacro(DenseCorrOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    const std::lock_guard<std::mutex> lock(lastErrorMutex);
    const std::string message = vtkMessageText(text ? text : "");
    // The executive's "returned failure for request" repeats an error already kept.
    if (message.find("returned failure for request") == std::string::npos || lastError.empty())
    {
      lastError = message;
    }
  }
  void DisplayWarningText(const char* text) override
  {
    std::cerr << "densecorr: warning: " << vtkMessageText(text ? text : "") << std::endl;
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayText(const char* text) override { std::cerr << (text ? text : "") << std::flush; }

protected:
  DenseCorrOutputWindow() = default;
};
vtkStandardNewMacro(DenseCorrOutputWindow);
} // namespace

std::string vtkMessageText(const std::string& text)
{
  std::string message = text;
  const auto start = message.find("): ");
  if (start != std::string::npos)
  {
    message.erase(0, start + 3);
  }
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  return message;
}

void routeVTKMessages()
{
  vtkNew<DenseCorrOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

std::string lastVTKError()
{
  const std::lock_guard<std::mutex> lock(lastErrorMutex);
  return lastError;
}

} // namespace densecorr::app
