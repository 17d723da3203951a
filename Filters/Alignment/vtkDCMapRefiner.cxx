// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCMapRefiner.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/RefineMaps.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDCMapRefiner);

void vtkDCMapRefiner::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto [sourceInput, targetInput, segmented] = densecorr::vtk::schema::readPairInputs(inputVector);
  auto& [source, target, pairing] = segmented;
  densecorr::MapRefinementOptions options;
  options.maximumIterations = this->MaximumIterations;
  options.relativeDecrease = this->RelativeDecrease;
  options.progress = this->ProgressRange(0.0, 1.0);
  const auto result = densecorr::refineMaps(source, target, pairing, options);
  for (const auto& warning : result.warnings)
  {
    this->Warn(warning);
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(sourceInput);
  densecorr::vtk::schema::writeSegmentedMesh(source, output, false);
  densecorr::vtk::schema::writeMapRefinement(result, output);
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(targetInput);
}

void vtkDCMapRefiner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "RelativeDecrease: " << this->RelativeDecrease << "\n";
}
