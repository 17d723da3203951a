// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCAlgorithm.h"

#include "densecorr/Mesh.h"

#include <vtkDataObject.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>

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
  try
  {
    this->UpdateProgress(0.0);
    this->ExecuteData(inputVector, outputVector);
    this->UpdateProgress(1.0);
    return 1;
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
  vtkErrorMacro(<< this->LastError);
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, port))
    {
      output->Initialize();
    }
  }
  return 0;
}

std::function<void(double)> vtkDCAlgorithm::ProgressRange(double start, double end)
{
  return [this, start, end](double fraction)
  { this->UpdateProgress(start + (end - start) * fraction); };
}
