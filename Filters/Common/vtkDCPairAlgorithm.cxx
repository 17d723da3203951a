// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCPairAlgorithm.h"

#include <vtkPolyData.h>

vtkDCPairAlgorithm::vtkDCPairAlgorithm()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

void vtkDCPairAlgorithm::SetSourceData(vtkPolyData* mesh)
{
  this->SetInputData(0, mesh);
}

void vtkDCPairAlgorithm::SetTargetData(vtkPolyData* mesh)
{
  this->SetInputData(1, mesh);
}

vtkPolyData* vtkDCPairAlgorithm::GetSourceOutput()
{
  return this->GetOutput(0);
}

vtkPolyData* vtkDCPairAlgorithm::GetTargetOutput()
{
  return this->GetOutput(1);
}

void vtkDCPairAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
