// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCCorrespondenceExtractor.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/CorrespondenceMap.h"

#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <string>

vtkStandardNewMacro(vtkDCCorrespondenceExtractor);

namespace
{
namespace schema = densecorr::vtk::schema;

/// The input mesh of `side` with the map of its points to the `other` side.
void fillOutput(const densecorr::SegmentedMesh& side, const densecorr::PointMap& map,
  const std::string& other, vtkPolyData* output)
{
  const Eigen::Index n = side.ownPoints;
  const densecorr::TriangleMesh input{
    side.position.topRows(n), side.inputTriangles.topRows(side.patchStart)};
  output->ShallowCopy(schema::mappingPolyData(input,
    {map.inputTriangle.head(n), map.inputBarycentric.topRows(n), map.point.topRows(n)}, other));
  schema::writeMapCounts(map, output->GetFieldData());
}
} // namespace

void vtkDCCorrespondenceExtractor::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const auto [source, target, pairing] =
    schema::readSegmentedPair(vtkPolyData::GetData(inputVector[0], 0),
      vtkPolyData::GetData(inputVector[1], 0), "source mesh", "target mesh");
  this->UpdateProgress(0.05);
  this->CheckAbortOrThrow();

  densecorr::CorrespondenceOptions options;
  options.outsideTolerance = this->OutsideTolerance;
  options.landmarkNames = source.landmarkNames;
  options.progress = this->ProgressRange(0.05, 0.95);
  const auto map = densecorr::extractCorrespondence(source, target, pairing, options);
  fillOutput(source, map.sourceToTarget, "Target", vtkPolyData::GetData(outputVector, 0));
  fillOutput(target, map.targetToSource, "Source", vtkPolyData::GetData(outputVector, 1));
  for (const auto& warning : map.warnings)
  {
    this->Warn(warning);
  }
}

void vtkDCCorrespondenceExtractor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OutsideTolerance: " << this->OutsideTolerance << "\n";
}
