// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCCageDeformer.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/DeformByCages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

vtkStandardNewMacro(vtkDCCageDeformer);

namespace
{
/// The input's own arrays on the split source: each triangle gets the data
/// of the triangle it came from, each added point its cell's point data
/// interpolated at its place (the stage arrays are written over them).
vtkSmartPointer<vtkPolyData> withSplits(
  vtkPolyData* input, const densecorr::Triangles& triangles, const densecorr::CageSplits& splits)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  vtkNew<vtkCellArray> polys;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    const vtkIdType ids[3] = {triangles(f, 0), triangles(f, 1), triangles(f, 2)};
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
  vtkCellData* cellsIn = input->GetCellData();
  output->GetCellData()->CopyAllocate(cellsIn, triangles.rows());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    output->GetCellData()->CopyData(cellsIn, splits.triangleOrigin[f], f);
  }
  vtkPointData* pointsIn = input->GetPointData();
  const vtkIdType own = input->GetNumberOfPoints();
  const auto added = static_cast<vtkIdType>(splits.addedPointTriangle.size());
  // CopyAllocate, not InterpolateAllocate, which leaves out integer arrays.
  output->GetPointData()->CopyAllocate(pointsIn, own + added);
  for (vtkIdType v = 0; v < own; ++v)
  {
    output->GetPointData()->CopyData(pointsIn, v, v);
  }
  vtkNew<vtkIdList> corners;
  for (vtkIdType a = 0; a < added; ++a)
  {
    input->GetCellPoints(splits.addedPointTriangle[a], corners);
    double weights[3] = {splits.addedPointWeights(a, 0), splits.addedPointWeights(a, 1),
      splits.addedPointWeights(a, 2)};
    output->GetPointData()->InterpolatePoint(pointsIn, own + a, corners, weights);
  }
  return output;
}
} // namespace

void vtkDCCageDeformer::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto [sourceInput, targetInput, segmented] = densecorr::vtk::schema::readPairInputs(inputVector);
  auto& [source, target, pairing] = segmented;
  densecorr::CageOptions options;
  options.maxSteps = this->MaximumSteps;
  options.progress = this->ProgressRange(0.0, 1.0);
  const auto result = densecorr::deformByCages(source, target, pairing, options);
  for (const auto& warning : result.warnings)
  {
    this->Warn(warning);
  }
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (result.splits.empty())
  {
    output->ShallowCopy(sourceInput);
  }
  else
  {
    output->ShallowCopy(withSplits(sourceInput, source.triangles, result.splits));
  }
  densecorr::vtk::schema::writeSegmentedMesh(source, output, !result.splits.empty());
  densecorr::vtk::schema::writeCageTable(result.table, output->GetFieldData());
  vtkPolyData::GetData(outputVector, 1)->ShallowCopy(targetInput);
}

void vtkDCCageDeformer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
}
