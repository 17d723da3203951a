// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCAlgorithm.h"

#include "densecorr/Mesh.h"

#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>

#include <algorithm>
#include <new>

void vtkDCAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}

int vtkDCAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  this->LastUpdateCancelled = false;
  this->Warnings.clear();
  try
  {
    this->UpdateProgress(0.0);
    this->CheckAbortOrThrow();
    this->ExecuteData(inputVector, outputVector);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const densecorr::Cancelled&)
  {
    // Aborted VTK filters just stop: no error message, empty outputs.
    this->LastError = std::string(this->GetClassName()) + ": cancelled by the user";
    this->LastUpdateCancelled = true;
    // The abort is spent: the next update runs in full.
    this->SetAbortExecute(0);
  }
  catch (const densecorr::Error& error)
  {
    this->LastError = error.what();
  }
  catch (const std::bad_alloc&)
  {
    this->LastError = "out of memory";
  }
  catch (const std::exception& error)
  {
    this->LastError = std::string("internal error: ") + error.what();
  }
  if (!this->LastUpdateCancelled)
  {
    vtkErrorMacro(<< this->LastError);
  }
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
  // A cancel is no failure of the request (which the executive would report
  // as an error): the filter just stopped, as aborted VTK filters do.
  return this->LastUpdateCancelled ? 1 : 0;
}

int vtkDCAlgorithm::GetNumberOfWarnings() const
{
  return static_cast<int>(this->Warnings.size());
}

const char* vtkDCAlgorithm::GetWarning(int i) const
{
  return i >= 0 && i < this->GetNumberOfWarnings() ? this->Warnings[i].c_str() : "";
}

void vtkDCAlgorithm::Warn(const std::string& text)
{
  this->Warnings.push_back(text);
  // Observers get the text itself, not VTK's formatted message (file, line,
  // class and address before it): nobody has to take that apart again.
  if (this->HasObserver(vtkCommand::WarningEvent))
  {
    this->InvokeEvent(vtkCommand::WarningEvent, const_cast<char*>(text.c_str()));
  }
  else
  {
    vtkWarningMacro(<< text);
  }
}

std::function<void(double)> vtkDCAlgorithm::ProgressRange(double start, double end)
{
  return [this, start, end](double fraction)
  {
    this->UpdateProgress(start + (end - start) * fraction);
    this->CheckAbortOrThrow();
  };
}

void vtkDCAlgorithm::CheckAbortOrThrow()
{
  if (this->GetAbortExecute())
  {
    throw densecorr::Cancelled();
  }
}

int vtkDCAlgorithm::FillLandmarkPortInformation(vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}
