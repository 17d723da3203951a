// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCBoundaryTransfer.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/TransferBoundaries.h"

#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDCBoundaryTransfer);

namespace
{
densecorr::ReferenceRule referenceRule(int reference)
{
  switch (reference)
  {
    case vtkDCBoundaryTransfer::SOURCE:
      return densecorr::ReferenceRule::Source;
    case vtkDCBoundaryTransfer::TARGET:
      return densecorr::ReferenceRule::Target;
    default:
      return densecorr::ReferenceRule::LowerDistortion;
  }
}
} // namespace

void vtkDCBoundaryTransfer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto [sourceInput, targetInput, segmented] = densecorr::vtk::schema::readPairInputs(inputVector);
  auto& [source, target, pairing] = segmented;
  const auto result = densecorr::transferBoundaries(
    source, target, pairing, referenceRule(this->Reference), this->ProgressRange(0.0, 1.0));
  for (const auto& warning : result.warnings)
  {
    this->Warn(warning);
  }
  vtkPolyData* sourceOutput = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* targetOutput = vtkPolyData::GetData(outputVector, 1);
  sourceOutput->ShallowCopy(sourceInput);
  targetOutput->ShallowCopy(targetInput);
  densecorr::vtk::schema::writeSegmentedMesh(source, sourceOutput, false);
  densecorr::vtk::schema::writeSegmentedMesh(target, targetOutput, false);
  densecorr::vtk::schema::writeBoundaryTransfer(result.source, sourceOutput->GetFieldData());
  densecorr::vtk::schema::writeBoundaryTransfer(result.target, targetOutput->GetFieldData());
}

void vtkDCBoundaryTransfer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* const rules[] = {"lower distortion", "source", "target"};
  os << indent << "Reference: " << rules[this->Reference] << "\n";
}
