// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr flatten: stage 2 on a disk mesh or on a segmented mesh.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Progress.h"
#include "StageOptions.h"

#include "vtkDCABFFlattener.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/Geometry.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <cmath>
#include <iomanip>
#include <iostream>

namespace densecorr::app
{

const char* const flattenUsage =
  "usage: densecorr flatten MESH --output OUT.vtp [flatten options]\n"
  "\n"
  "Flattens MESH with ABF++: a mesh that is a topological disk, or a segmented mesh\n"
  "(from 'densecorr cut'), each of whose parts (PartId) is flattened on its own.\n"
  "OUT.vtp has the planar points (z = 0), the 3-D ones in the array Position3D, and\n"
  "per-face and per-part distortion; the per-part figures are printed.\n"
  "\n" DENSECORR_FLATTEN_OPTIONS_HELP;

namespace
{
void printMetrics(vtkPolyData* flat)
{
  vtkFieldData* field = flat->GetFieldData();
  auto* method =
    vtkStringArray::SafeDownCast(field->GetAbstractArray(densecorr::vtk::schema::PartMethod));
  auto* note =
    vtkStringArray::SafeDownCast(field->GetAbstractArray(densecorr::vtk::schema::PartNote));
  auto value = [&](const char* name, vtkIdType p)
  { return field->GetArray(name)->GetComponent(p, 0); };
  auto count = [&](const char* name, vtkIdType p) { return std::lround(value(name, p)); };
  // Degenerate triangles are counted apart from the flipped ones; the
  // Flipped cell array marks both when their signed area is below zero.
  std::cout << "part  method  iterations  stretch L2  stretch Linf  angle error (mean, max deg)  "
               "flipped  degenerate  time (s)\n";
  for (vtkIdType p = 0; p < method->GetNumberOfValues(); ++p)
  {
    std::cout << std::setw(4) << p << "  " << std::setw(6) << method->GetValue(p) << "  "
              << std::setw(10) << count(densecorr::vtk::schema::PartIterations, p) << "  "
              << std::fixed << std::setprecision(4) << std::setw(10)
              << value(densecorr::vtk::schema::PartStretchL2, p) << "  " << std::setw(12)
              << value(densecorr::vtk::schema::PartStretchLinf, p) << "  " << std::setprecision(3)
              << std::setw(12)
              << value(densecorr::vtk::schema::PartAngleErrorMean, p) * 180.0 / densecorr::pi
              << ", " << std::setw(8)
              << value(densecorr::vtk::schema::PartAngleErrorMax, p) * 180.0 / densecorr::pi
              << "        " << std::setw(7) << count(densecorr::vtk::schema::PartFlipped, p) << "  "
              << std::setw(10) << count(densecorr::vtk::schema::PartDegenerate, p) << "  "
              << std::setw(8) << value(densecorr::vtk::schema::PartSeconds, p) << "\n";
    if (count(densecorr::vtk::schema::PartConverged, p) == 0)
    {
      std::cout << "      " << note->GetValue(p) << "\n";
    }
  }
}
} // namespace

int runFlatten(const std::vector<std::string>& args)
{
  const CommandLine line(args, join({{"output"}, FlattenOptions::options}), {});
  const FlattenOptions options(line);
  if (line.positional().size() != 1)
  {
    throw UsageError{"expected one mesh"};
  }
  requireDistinctFiles({{"MESH", line.positional()[0]}}, {{"--output", line.required("output")}});
  StagedOutput output(line.required("output"), StagedOutput::Kind::File);
  Progress progress;
  auto mesh = densecorr::vtk::readMesh(line.positional()[0]);
  vtkNew<vtkDCABFFlattener> flattener;
  flattener->SetInputData(mesh);
  options.applyTo(flattener);
  progress.watch(flattener, "flattening");
  flattener->Update();
  progress.finish();
  if (*flattener->GetLastError())
  {
    throw Error(line.positional()[0] + ": " + flattener->GetLastError());
  }
  densecorr::vtk::writePolyData(
    flattener->GetOutput(), output.staging().string(), output.shownName());
  output.commit();
  printMetrics(flattener->GetOutput());
  return 0;
}

} // namespace densecorr::app
