// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCFlatPair.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSegmentedMesh.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

namespace densecorr::vtk
{

double FlatSide::partValue(const char* arrayName, int p) const
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(arrayName);
  if (!array || array->GetNumberOfTuples() <= p)
  {
    throw Error(name + ": has no field array '" + arrayName + "' for part " + std::to_string(p) +
      "; flatten it first (vtkDCABFFlattener)");
  }
  return array->GetComponent(p, 0);
}

namespace
{
FlatSide readSide(vtkPolyData* input, const std::string& name)
{
  FlatSide side;
  side.name = name;
  side.mesh = triangulateInOrder(input);
  side.triangles = toTriangleMesh(side.mesh, name);
  side.uv = planarPoints(side.mesh);
  side.positions = positions3D(side.mesh, name);
  vtkDataArray* landmarks = side.mesh->GetPointData()->GetArray("LandmarkId");
  if (!landmarks)
  {
    throw Error(
      name + ": has no 'LandmarkId' point array; run the path cutter (vtkDCPathCutter) first");
  }
  side.landmark = toIndices(landmarks);
  for (const auto& triangles : trianglesOfParts(side.mesh))
  {
    side.parts.push_back(
      indexPart(side.triangles.triangles, side.triangles.vertexCount(), triangles));
  }
  return side;
}
} // namespace

FlatPair readFlatPair(vtkPolyData* source, vtkPolyData* target)
{
  FlatPair pair;
  pair.source = readSide(source, "source");
  pair.target = readSide(target, "target");
  pair.landmarkNames = landmarkNames(pair.source.mesh, "source");
  pair.pairing = pairParts(partLandmarkSets(pair.source.mesh, "source"),
    partLandmarkSets(pair.target.mesh, "target"), pair.landmarkNames);
  return pair;
}

vtkSmartPointer<vtkPolyData> withPlanarPoints(const FlatSide& side, const Points2& uv)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(side.mesh);
  setPlanarPoints(output, uv);
  return output;
}

} // namespace densecorr::vtk
