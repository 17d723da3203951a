// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCSegmentedMesh.h"

#include "densecorr/Mesh.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>

namespace densecorr::vtk
{

namespace
{
vtkDataArray* requiredArray(vtkDataSetAttributes* data, const char* name, const std::string& what)
{
  vtkDataArray* array = data->GetArray(name);
  if (!array)
  {
    throw Error(
      what + ": has no '" + name + "' array; run the path cutter (vtkDCPathCutter) first");
  }
  return array;
}
} // namespace

std::vector<std::vector<int>> partLandmarkSets(vtkPolyData* segmented, const std::string& what)
{
  vtkDataArray* parts = requiredArray(segmented->GetCellData(), "PartId", what);
  vtkDataArray* landmarks = requiredArray(segmented->GetPointData(), "LandmarkId", what);
  std::vector<std::vector<int>> sets;
  for (vtkIdType f = 0; f < segmented->GetNumberOfCells(); ++f)
  {
    const auto part = static_cast<std::size_t>(parts->GetComponent(f, 0));
    if (part >= sets.size())
    {
      sets.resize(part + 1);
    }
    vtkIdType size;
    const vtkIdType* ids;
    segmented->GetCellPoints(f, size, ids);
    for (vtkIdType k = 0; k < size; ++k)
    {
      const int landmark = static_cast<int>(landmarks->GetComponent(ids[k], 0));
      if (landmark >= 0)
      {
        sets[part].push_back(landmark);
      }
    }
  }
  for (auto& set : sets)
  {
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
  }
  return sets;
}

std::vector<std::string> landmarkNames(vtkPolyData* segmented, const std::string& what)
{
  auto* names =
    vtkStringArray::SafeDownCast(segmented->GetFieldData()->GetAbstractArray("LandmarkNames"));
  if (!names)
  {
    throw Error(what + ": has no 'LandmarkNames' field data; run the path cutter first");
  }
  std::vector<std::string> result;
  for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
  {
    result.push_back(names->GetValue(i));
  }
  return result;
}

} // namespace densecorr::vtk
