// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCABFFlattener.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/FlattenParts.h"
#include "densecorr/Geometry.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDCABFFlattener);

void vtkDCABFFlattener::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto input = densecorr::vtk::triangulateInOrder(vtkPolyData::GetData(inputVector[0], 0));
  const auto mesh = densecorr::vtk::toTriangleMesh(input, "flattener input");
  const auto parts = densecorr::vtk::schema::readPartIds(input);

  densecorr::ABFOptions options;
  options.maxIterations = this->MaximumIterations;
  options.minimumAngle = this->MinimumAngle * densecorr::pi / 180.0;
  options.maximumAngle = this->MaximumAngle * densecorr::pi / 180.0;
  options.progress = this->ProgressRange(0.0, 1.0);
  const auto flattening = densecorr::flattenParts(mesh.points, mesh.triangles, parts, options);
  for (const auto& warning : flattening.warnings)
  {
    this->Warn(warning);
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  densecorr::vtk::schema::writeFlattening(flattening, mesh.points, output);
}

void vtkDCABFFlattener::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
}
