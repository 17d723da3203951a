// SPDX-License-Identifier: GPL-3.0-or-later
#include "vtkDCABFFlattener.h"

#include "vtkDCParts.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/ABF.h"
#include "densecorr/Distortion.h"
#include "densecorr/Parallel.h"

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
  const auto parts = densecorr::vtk::trianglesOfParts(input);

  densecorr::ABFOptions options;
  options.maxIterations = this->MaximumIterations;
  options.minimumAngle = this->MinimumAngle * M_PI / 180.0;
  options.maximumAngle = this->MaximumAngle * M_PI / 180.0;

  densecorr::Points2 uv = densecorr::Points2::Zero(mesh.vertexCount(), 2);
  Eigen::VectorXd faceL2 = Eigen::VectorXd::Zero(mesh.triangleCount());
  Eigen::VectorXd faceLinf = Eigen::VectorXd::Zero(mesh.triangleCount());
  Indices flippedFaces = Indices::Zero(mesh.triangleCount());
  struct PartFlattening
  {
    densecorr::FlattenResult flat;
    densecorr::Distortion distortion;
  };
  std::vector<PartFlattening> results(parts.size());
  std::vector<densecorr::vtk::PartIndex> indices(parts.size());
  // Each part reports its progress from its own thread; this thread shows
  // the sum and checks for an abort while they run (a cancel stops them).
  PartProgress progress(this, static_cast<int>(parts.size()));
  densecorr::parallelFor(
    static_cast<int>(parts.size()),
    [&](int p)
    {
      indices[p] = densecorr::vtk::indexPart(mesh.triangles, mesh.vertexCount(), parts[p]);
      const densecorr::Points positions = indices[p].gather(mesh.points);
      densecorr::ABFOptions partOptions = options;
      partOptions.progress = progress.Part(p);
      try
      {
        results[p].flat = densecorr::flattenABF(positions, indices[p].triangles, partOptions);
      }
      catch (const densecorr::Error& error)
      {
        throw densecorr::Error("part " + std::to_string(p) + ": " + error.what());
      }
      results[p].distortion =
        densecorr::measureDistortion(positions, indices[p].triangles, results[p].flat.uv);
    },
    progress.Finished(), 0, progress.Poll());

  PartTable table;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const auto& [flat, distortion] = results[p];
    if (!flat.converged || flat.smallestAreaScale < densecorr::protrusionAreaScale)
    {
      vtkWarningMacro(<< "part " << p << ": " << flat.note);
    }
    indices[p].scatter(flat.uv, uv);
    for (std::size_t t = 0; t < parts[p].size(); ++t)
    {
      faceL2[parts[p][t]] = distortion.faceStretchL2[static_cast<Eigen::Index>(t)];
      faceLinf[parts[p][t]] = distortion.faceStretchLinf[static_cast<Eigen::Index>(t)];
    }
    table.add(flat, distortion);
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
  densecorr::vtk::setPlanarPoints(output, uv);
  output->GetPointData()->AddArray(densecorr::vtk::doubleArray("Position3D", mesh.points));
  output->GetCellData()->AddArray(densecorr::vtk::doubleArray("StretchL2", faceL2));
  output->GetCellData()->AddArray(densecorr::vtk::doubleArray("StretchLinf", faceLinf));
  output->GetCellData()->AddArray(densecorr::vtk::intArray("Flipped", flippedFaces));
  table.store(output->GetFieldData());
}

void vtkDCABFFlattener::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "MaximumAngle: " << this->MaximumAngle << "\n";
}
