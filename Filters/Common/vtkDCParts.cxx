// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCParts.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <iomanip>
#include <sstream>

namespace densecorr::vtk
{

std::vector<std::vector<int>> trianglesOfParts(vtkPolyData* mesh)
{
  vtkDataArray* partIds = mesh->GetCellData()->GetArray("PartId");
  std::vector<std::vector<int>> parts(1);
  const vtkIdType cells = mesh->GetNumberOfCells();
  for (vtkIdType f = 0; f < cells; ++f)
  {
    const double id = partIds ? partIds->GetComponent(f, 0) : 0.0;
    // Every part has a triangle, so no id reaches the cell count: checked
    // before the id sizes anything (a huge one grew the list past 17 GB).
    if (!(id >= 0.0 && id < static_cast<double>(cells)))
    {
      std::ostringstream value;
      value << std::setprecision(17) << id;
      throw Error("cell " + std::to_string(f) + " has the PartId " + value.str() +
        ", outside 0 to " + std::to_string(cells - 1) + " (one part at least per triangle)");
    }
    const int part = static_cast<int>(id);
    if (part >= static_cast<int>(parts.size()))
    {
      parts.resize(part + 1);
    }
    parts[part].push_back(static_cast<int>(f));
  }
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (parts[p].empty())
    {
      throw Error(
        "part " + std::to_string(p) + " has no triangles (PartId values must be 0, 1, 2, ...)");
    }
  }
  return parts;
}

PartIndex indexPart(const Triangles& whole, int pointCount, const std::vector<int>& triangles)
{
  PartIndex part;
  std::vector<int> local(pointCount, -1);
  part.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& id = local[whole(triangles[t], k)];
      if (id < 0)
      {
        id = static_cast<int>(part.globalPoint.size());
        part.globalPoint.push_back(whole(triangles[t], k));
      }
      part.triangles(static_cast<Eigen::Index>(t), k) = id;
    }
  }
  return part;
}

Points2 planarPoints(vtkPolyData* mesh)
{
  Points2 uv(mesh->GetNumberOfPoints(), 2);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    uv.row(i) << x[0], x[1];
  }
  return uv;
}

Points positions3D(vtkPolyData* mesh, const std::string& what)
{
  vtkDataArray* positions = mesh->GetPointData()->GetArray("Position3D");
  if (!positions || positions->GetNumberOfComponents() != 3)
  {
    throw Error(what + ": has no 'Position3D' point array; flatten it first (vtkDCABFFlattener)");
  }
  Points result(mesh->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      result(i, c) = positions->GetComponent(i, c);
    }
  }
  return result;
}

void setPlanarPoints(vtkPolyData* mesh, const Points2& uv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(uv.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i)
  {
    points->SetPoint(i, uv(i, 0), uv(i, 1), 0.0);
  }
  mesh->SetPoints(points);
}

} // namespace densecorr::vtk
