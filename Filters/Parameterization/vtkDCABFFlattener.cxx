// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCABFFlattener.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/ABF.h"
#include "densecorr/Distortion.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkDCABFFlattener);

namespace
{
using densecorr::Indices;

/// The triangles of each part, as indices into the whole mesh's triangles.
std::vector<std::vector<int>> trianglesOfParts(vtkPolyData* mesh, int triangles)
{
  vtkDataArray* partIds = mesh->GetCellData()->GetArray("PartId");
  std::vector<std::vector<int>> parts(1);
  for (int f = 0; f < triangles; ++f)
  {
    const int part = partIds ? static_cast<int>(partIds->GetComponent(f, 0)) : 0;
    if (part < 0)
    {
      throw densecorr::Error(
        "cell " + std::to_string(f) + " has the negative PartId " + std::to_string(part));
    }
    if (part >= static_cast<int>(parts.size()))
    {
      parts.resize(part + 1);
    }
    parts[part].push_back(f);
  }
  return parts;
}

/// One part as a mesh of its own: its points renumbered in order of first use.
struct PartMesh
{
  densecorr::TriangleMesh mesh;
  std::vector<int> globalPoint;
};

PartMesh extractPart(const densecorr::TriangleMesh& whole, const std::vector<int>& triangles)
{
  PartMesh part;
  std::vector<int> local(whole.vertexCount(), -1);
  part.mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      int& id = local[whole.triangles(triangles[t], k)];
      if (id < 0)
      {
        id = static_cast<int>(part.globalPoint.size());
        part.globalPoint.push_back(whole.triangles(triangles[t], k));
      }
      part.mesh.triangles(static_cast<Eigen::Index>(t), k) = id;
    }
  }
  part.mesh.points.resize(static_cast<Eigen::Index>(part.globalPoint.size()), 3);
  for (std::size_t v = 0; v < part.globalPoint.size(); ++v)
  {
    part.mesh.points.row(static_cast<Eigen::Index>(v)) = whole.points.row(part.globalPoint[v]);
  }
  return part;
}

/// Per-part figures, gathered into field data arrays at the end.
struct PartTable
{
  std::vector<double> stretchL2, stretchLinf, angleErrorMean, angleErrorMax, seconds;
  std::vector<int> flipped, degenerate, iterations, converged;
  std::vector<std::string> method, note;

  void add(const densecorr::FlattenResult& flat, const densecorr::Distortion& distortion)
  {
    stretchL2.push_back(distortion.stretchL2);
    stretchLinf.push_back(distortion.stretchLinf);
    angleErrorMean.push_back(distortion.angleErrorMean);
    angleErrorMax.push_back(distortion.angleErrorMax);
    seconds.push_back(flat.seconds);
    flipped.push_back(distortion.flippedCount);
    degenerate.push_back(distortion.degenerateCount);
    iterations.push_back(flat.iterations);
    converged.push_back(flat.converged ? 1 : 0);
    method.push_back(flat.method == densecorr::FlattenMethod::ABF ? "ABF++" : "LSCM");
    note.push_back(flat.note);
  }

  void store(vtkFieldData* field) const
  {
    auto doubles = [&](const char* name, const std::vector<double>& values)
    {
      field->AddArray(densecorr::vtk::doubleArray(name,
        Eigen::Map<const Eigen::VectorXd>(
          values.data(), static_cast<Eigen::Index>(values.size()))));
    };
    auto ints = [&](const char* name, const std::vector<int>& values)
    {
      field->AddArray(densecorr::vtk::intArray(
        name, Eigen::Map<const Indices>(values.data(), static_cast<Eigen::Index>(values.size()))));
    };
    auto strings = [&](const char* name, const std::vector<std::string>& values)
    {
      vtkNew<vtkStringArray> array;
      array->SetName(name);
      for (const auto& value : values)
      {
        array->InsertNextValue(value);
      }
      field->AddArray(array);
    };
    doubles("PartStretchL2", stretchL2);
    doubles("PartStretchLinf", stretchLinf);
    doubles("PartAngleErrorMean", angleErrorMean);
    doubles("PartAngleErrorMax", angleErrorMax);
    doubles("PartSeconds", seconds);
    ints("PartFlipped", flipped);
    ints("PartDegenerate", degenerate);
    ints("PartIterations", iterations);
    ints("PartConverged", converged);
    strings("PartMethod", method);
    strings("PartNote", note);
  }
};
} // namespace

void vtkDCABFFlattener::ExecuteData(
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* rawInput = vtkPolyData::GetData(inputVector[0], 0);
  auto input = densecorr::vtk::triangulateInOrder(rawInput);
  const auto mesh = densecorr::vtk::toTriangleMesh(input, "flattener input");
  const auto parts = trianglesOfParts(input, mesh.triangleCount());

  densecorr::ABFOptions options;
  options.maxIterations = this->MaxIterations;
  options.minimumAngle = this->MinimumAngle * M_PI / 180.0;
  options.maximumAngle = this->MaximumAngle * M_PI / 180.0;

  densecorr::Points2 uv = densecorr::Points2::Zero(mesh.vertexCount(), 2);
  Eigen::VectorXd faceL2 = Eigen::VectorXd::Zero(mesh.triangleCount());
  Eigen::VectorXd faceLinf = Eigen::VectorXd::Zero(mesh.triangleCount());
  Indices flippedFaces = Indices::Zero(mesh.triangleCount());
  PartTable table;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    if (parts[p].empty())
    {
      throw densecorr::Error(
        "part " + std::to_string(p) + " has no triangles (PartId values must be 0, 1, 2, ...)");
    }
    const PartMesh part = extractPart(mesh, parts[p]);
    densecorr::FlattenResult flat;
    try
    {
      flat = densecorr::flattenABF(part.mesh.points, part.mesh.triangles, options);
    }
    catch (const densecorr::Error& error)
    {
      throw densecorr::Error("part " + std::to_string(p) + ": " + error.what());
    }
    const auto distortion =
      densecorr::measureDistortion(part.mesh.points, part.mesh.triangles, flat.uv);
    if (flat.method != densecorr::FlattenMethod::ABF)
    {
      vtkWarningMacro(<< "part " << p << ": " << flat.note);
    }
    for (std::size_t v = 0; v < part.globalPoint.size(); ++v)
    {
      uv.row(part.globalPoint[v]) = flat.uv.row(static_cast<Eigen::Index>(v));
    }
    for (std::size_t t = 0; t < parts[p].size(); ++t)
    {
      faceL2[parts[p][t]] = distortion.faceStretchL2[static_cast<Eigen::Index>(t)];
      faceLinf[parts[p][t]] = distortion.faceStretchLinf[static_cast<Eigen::Index>(t)];
    }
    table.add(flat, distortion);
    this->UpdateProgress(static_cast<double>(p + 1) / parts.size());
  }
  // Flips are judged on the output itself, so that the array tells what a viewer sees.
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    const Eigen::Vector2d a = uv.row(mesh.triangles(f, 0));
    const Eigen::Vector2d b = uv.row(mesh.triangles(f, 1));
    const Eigen::Vector2d c = uv.row(mesh.triangles(f, 2));
    const double area = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    flippedFaces[f] = area < 0.0 ? 1 : 0;
  }

  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->ShallowCopy(input);
  vtkNew<vtkPoints> planar;
  planar->SetDataTypeToDouble();
  planar->SetNumberOfPoints(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    planar->SetPoint(v, uv(v, 0), uv(v, 1), 0.0);
  }
  output->SetPoints(planar);
  output->GetPointData()->AddArray(densecorr::vtk::doubleArray("Position3D", mesh.points));
  output->GetCellData()->AddArray(densecorr::vtk::doubleArray("StretchL2", faceL2));
  output->GetCellData()->AddArray(densecorr::vtk::doubleArray("StretchLinf", faceLinf));
  output->GetCellData()->AddArray(densecorr::vtk::intArray("Flipped", flippedFaces));
  table.store(output->GetFieldData());
}

void vtkDCABFFlattener::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
}
