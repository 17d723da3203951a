// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCMorph.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/MapTransfer.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <limits>

vtkStandardNewMacro(vtkDCMorph);

void vtkDCMorph::ExecuteData(vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  namespace schema = densecorr::vtk::schema;
  const std::string what = "vtkDCMorph's input";
  const densecorr::MeshMap map = schema::readMeshMap(
    input, schema::mappedOnto(input, what), std::numeric_limits<int>::max(), what);
  const densecorr::Points moved =
    densecorr::morphPoints(densecorr::vtk::toTriangleMesh(input, what).points, map, this->Blend);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  vtkNew<vtkPoints> placed;
  placed->SetDataTypeToDouble();
  placed->SetNumberOfPoints(moved.rows());
  for (vtkIdType v = 0; v < moved.rows(); ++v)
  {
    placed->SetPoint(v, moved(v, 0), moved(v, 1), moved(v, 2));
  }
  output->SetPoints(placed);
}

void vtkDCMorph::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Blend: " << this->Blend << "\n";
}
