// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCAlgorithm.h"

#include "densecorr/Mesh.h"
#include "densecorr/Parallel.h"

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

vtkDCAlgorithm::PartProgress::PartProgress(
  vtkDCAlgorithm* filter, int parts, double start, double end)
  : Filter(filter)
  , Start(start)
  , End(end)
  , Fractions(std::max(parts, 0))
{
  for (auto& fraction : this->Fractions)
  {
    fraction = 0.0;
  }
}

std::function<void(double)> vtkDCAlgorithm::PartProgress::Part(int p)
{
  return [this, p](double fraction)
  {
    this->Fractions[p].store(fraction, std::memory_order_relaxed);
    densecorr::parallelCheckpoint();
  };
}

std::function<void()> vtkDCAlgorithm::PartProgress::Poll()
{
  return [this] { this->Report(); };
}

std::function<void(int)> vtkDCAlgorithm::PartProgress::Finished()
{
  return [this](int ended)
  {
    this->Ended = ended;
    this->Report();
  };
}

void vtkDCAlgorithm::PartProgress::Report()
{
  double sum = 0.0;
  for (const auto& fraction : this->Fractions)
  {
    sum += fraction.load(std::memory_order_relaxed);
  }
  const double parts = static_cast<double>(this->Fractions.size());
  const double done = parts > 0 ? std::max(sum, static_cast<double>(this->Ended)) / parts : 1.0;
  this->Filter->UpdateProgress(this->Start + (this->End - this->Start) * done);
  this->Filter->CheckAbortOrThrow();
}
