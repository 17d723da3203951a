// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCMeshMap.h"

#include "vtkDCPolyDataConversion.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <string>

namespace densecorr::vtk
{

namespace
{
vtkDataArray* mapArray(
  vtkPolyData* polyData, const std::string& name, int components, const std::string& what)
{
  vtkDataArray* array = polyData->GetPointData()->GetArray(name.c_str());
  if (!array)
  {
    throw densecorr::Error(what + ": has no point array '" + name +
      "'; expected a mapping as `densecorr map` writes it (FORMATS.md)");
  }
  if (array->GetNumberOfComponents() != components ||
    array->GetNumberOfTuples() != polyData->GetNumberOfPoints())
  {
    throw densecorr::Error(what + ": the point array '" + name + "' must have " +
      std::to_string(components) + " component(s) and one tuple per point");
  }
  return array;
}

} // namespace

/// The map stored on `polyData` towards the `other` side ("Target" or "Source").
MeshMap readMeshMap(
  vtkPolyData* polyData, const std::string& other, int otherTriangles, const std::string& what)
{
  vtkDataArray* cells = mapArray(polyData, other + "CellId", 1, what);
  vtkDataArray* weights = mapArray(polyData, other + "Barycentric", 3, what);
  vtkDataArray* points = mapArray(polyData, other + "Point", 3, what);
  const vtkIdType n = polyData->GetNumberOfPoints();
  MeshMap map;
  map.triangle = densecorr::vtk::toIndices(cells);
  map.barycentric.resize(n, 3);
  map.point.resize(n, 3);
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (map.triangle[v] < -1 || map.triangle[v] >= otherTriangles)
    {
      throw densecorr::Error(what + ": point " + std::to_string(v) + " has " + other + "CellId " +
        std::to_string(map.triangle[v]) + ", not a triangle of the " +
        (other == "Target" ? "target" : "source") + " mesh");
    }
    for (int k = 0; k < 3; ++k)
    {
      map.barycentric(v, k) = weights->GetComponent(v, k);
      map.point(v, k) = points->GetComponent(v, k);
    }
  }
  return map;
}

vtkSmartPointer<vtkPolyData> mappingPolyData(
  const TriangleMesh& mesh, const MeshMap& map, const std::string& other)
{
  auto polyData = toPolyData(mesh);
  vtkPointData* points = polyData->GetPointData();
  points->AddArray(idArray((other + "CellId").c_str(), map.triangle));
  points->AddArray(doubleArray((other + "Barycentric").c_str(), map.barycentric));
  points->AddArray(doubleArray((other + "Point").c_str(), map.point));
  return polyData;
}

} // namespace densecorr::vtk
