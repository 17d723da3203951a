// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr cut: stage 1 on one mesh, or on a source/target pair with the
// parts paired.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Progress.h"
#include "StageOptions.h"

#include "vtkDCPathCutter.h"
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/PartPairing.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

namespace densecorr::app
{

const char* const cutUsage =
  "usage: densecorr cut MESH --landmarks L.json --side source|target --output OUT.vtp\n"
  "                     [--paths PATHS.vtp] [cut options]\n"
  "       densecorr cut SOURCE TARGET --landmarks L.json --output DIR [cut options]\n"
  "\n"
  "Cuts meshes along the closed paths of a landmark file into disk-like parts.\n"
  "With one mesh, writes the segmented mesh to OUT.vtp (and the paths as polylines to\n"
  "PATHS.vtp). With two, cuts both, pairs their parts by landmarks and writes\n"
  "DIR/source_cut.vtp, DIR/target_cut.vtp, DIR/source_paths.vtp, DIR/target_paths.vtp.\n"
  "Outputs appear only when the whole command succeeds.\n"
  "\n" DENSECORR_CUT_OPTIONS_HELP;
namespace
{
struct CutSide
{
  vtkSmartPointer<vtkPolyData> segmented;
  vtkSmartPointer<vtkPolyData> paths;
  double seconds = 0.0;
};

CutSide cutMesh(const std::string& meshFile, const std::string& landmarks, int side,
  const CutOptions& options, Progress& progress)
{
  const auto start = std::chrono::steady_clock::now();
  auto mesh = densecorr::vtk::readMesh(meshFile);
  vtkNew<vtkDCPathCutter> cutter;
  cutter->SetInputData(mesh);
  cutter->SetLandmarkFileName(landmarks.c_str());
  cutter->SetSide(side);
  options.applyTo(cutter);
  progress.watch(
    cutter, std::string("cutting ") + (side == vtkDCPathCutter::SOURCE ? "source" : "target"));
  cutter->Update();
  progress.finish();
  if (*cutter->GetLastError())
  {
    throw Error(meshFile + ": " + cutter->GetLastError());
  }
  CutSide result;
  result.segmented = cutter->GetOutput(0);
  result.paths = cutter->GetOutput(1);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void printSummary(const std::string& label, const CutSide& cut)
{
  namespace schema = densecorr::vtk::schema;
  vtkFieldData* field = cut.segmented->GetFieldData();
  const auto partLandmarks = schema::readPartLandmarks(field);
  vtkDataArray* euler = field->GetArray(schema::PartEulerCharacteristic);
  vtkDataArray* loops = field->GetArray(schema::PartBoundaryLoops);
  std::cout << label << ": " << cut.segmented->GetNumberOfPoints() << " points, "
            << cut.segmented->GetNumberOfCells() << " triangles, " << partLandmarks.size()
            << " parts, cut in " << std::fixed << std::setprecision(3) << cut.seconds << " s\n";
  for (std::size_t p = 0; p < partLandmarks.size(); ++p)
  {
    std::cout << "  part " << p << ": landmarks {";
    for (std::size_t i = 0; i < partLandmarks[p].size(); ++i)
    {
      std::cout << (i ? "," : "") << partLandmarks[p][i];
    }
    std::cout << "}, Euler characteristic " << static_cast<int>(euler->GetComponent(p, 0)) << ", "
              << static_cast<int>(loops->GetComponent(p, 0)) << " boundary loop(s)\n";
  }
  const auto names = schema::readSegmentedMesh(cut.segmented, label, false).landmarkNames;
  vtkCellData* segments = cut.paths->GetCellData();
  for (vtkIdType s = 0; s < cut.paths->GetNumberOfCells(); ++s)
  {
    const auto from =
      static_cast<int>(segments->GetArray(schema::FromLandmark)->GetComponent(s, 0));
    const auto to = static_cast<int>(segments->GetArray(schema::ToLandmark)->GetComponent(s, 0));
    std::cout << "  segment " << names[from] << " - " << names[to] << ": length "
              << std::setprecision(6) << segments->GetArray(schema::Length)->GetComponent(s, 0)
              << "\n";
  }
}

int cutOne(const CommandLine& line, const CutOptions& options, Progress& progress)
{
  const std::string landmarks = line.required("landmarks");
  line.required("side");
  const std::string side = line.choice("side", {"source", "target"}, "source");
  std::vector<std::pair<std::string, std::string>> outputs = {
    {"--output", line.required("output")}};
  if (line.has("paths"))
  {
    outputs.emplace_back("--paths", line.value("paths", ""));
  }
  requireDistinctFiles({{"MESH", line.positional()[0]}, {"--landmarks", landmarks}}, outputs);
  StagedOutput output(line.required("output"), StagedOutput::Kind::File);
  std::unique_ptr<StagedOutput> paths;
  if (line.has("paths"))
  {
    paths = std::make_unique<StagedOutput>(line.value("paths", ""), StagedOutput::Kind::File);
  }
  const CutSide cut = cutMesh(line.positional()[0], landmarks,
    side == "source" ? vtkDCPathCutter::SOURCE : vtkDCPathCutter::TARGET, options, progress);
  densecorr::vtk::writePolyData(cut.segmented, output.staging().string(), output.shownName());
  if (paths)
  {
    densecorr::vtk::writePolyData(cut.paths, paths->staging().string(), paths->shownName());
    paths->commit();
  }
  output.commit();
  printSummary(side, cut);
  return 0;
}

int cutPair(const CommandLine& line, const CutOptions& options, Progress& progress)
{
  const std::string landmarks = line.required("landmarks");
  if (line.has("side") || line.has("paths"))
  {
    throw UsageError{"--side and --paths are for cutting one mesh; with two, both are cut"};
  }
  requireDistinctFiles({{"SOURCE", line.positional()[0]}, {"TARGET", line.positional()[1]},
                         {"--landmarks", landmarks}},
    {{"--output", line.required("output")}});
  StagedOutput output(line.required("output"), StagedOutput::Kind::Directory);
  const CutSide source =
    cutMesh(line.positional()[0], landmarks, vtkDCPathCutter::SOURCE, options, progress);
  const CutSide target =
    cutMesh(line.positional()[1], landmarks, vtkDCPathCutter::TARGET, options, progress);
  const auto sourceMesh =
    densecorr::vtk::schema::readSegmentedMesh(source.segmented, "source", false);
  const auto pairing = densecorr::pairParts(densecorr::partLandmarkSets(sourceMesh),
    densecorr::partLandmarkSets(
      densecorr::vtk::schema::readSegmentedMesh(target.segmented, "target", false)),
    sourceMesh.landmarkNames);
  const std::pair<vtkPolyData*, const char*> files[] = {{source.segmented, "source_cut.vtp"},
    {target.segmented, "target_cut.vtp"}, {source.paths, "source_paths.vtp"},
    {target.paths, "target_paths.vtp"}};
  for (const auto& [mesh, name] : files)
  {
    densecorr::vtk::writePolyData(mesh, output.file(name).string(), output.shownName(name));
  }
  output.commit();
  printSummary("source", source);
  printSummary("target", target);
  std::cout << "pairs (source part -> target part):";
  for (std::size_t p = 0; p < pairing.targetOfSource.size(); ++p)
  {
    std::cout << " " << p << "->" << pairing.targetOfSource[p];
  }
  std::cout << "\n";
  return 0;
}
} // namespace

int runCut(const std::vector<std::string>& args)
{
  const CommandLine line(
    args, join({{"landmarks", "side", "output", "paths"}, CutOptions::options}), CutOptions::flags);
  // Every option is checked before any work.
  const CutOptions options(line);
  Progress progress;
  switch (line.positional().size())
  {
    case 1:
      return cutOne(line, options, progress);
    case 2:
      return cutPair(line, options, progress);
    default:
      throw UsageError{"expected one mesh (with --side) or two meshes (source and target)"};
  }
}

} // namespace densecorr::app
