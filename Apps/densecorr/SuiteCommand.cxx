// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr suite: writes the benchmark pairs with exact ground truth.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"

#include "vtkDCMeshMap.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/SuiteGenerator.h"

#include <vtkPolyData.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace densecorr::app
{

const char* const suiteUsage =
  "usage: densecorr suite --output DIR [--size small|full]\n"
  "\n"
  "Writes the benchmark suite: pairs of meshes with exact ground truth, each in\n"
  "DIR/CASE/: source.vtp, target.vtp, landmarks.json (for 'densecorr map'),\n"
  "ground_truth.csv (docs/FORMATS.md) and exact/ (the exact mapping, in the\n"
  "format of 'densecorr map --output', for 'densecorr evaluate --mapping'). Cases:\n"
  "torus (genus 1, non-isometric warp, 4 closed paths) and sheet_bend (a disk, bent\n"
  "and stretched). small: a few thousand vertices per mesh; full: 16 times more.\n";

namespace
{
void writeCase(const SuiteCase& c, const std::filesystem::path& directory)
{
  std::filesystem::create_directories(directory / "exact");
  densecorr::vtk::writePolyData(
    densecorr::vtk::toPolyData(c.source), (directory / "source.vtp").string());
  densecorr::vtk::writePolyData(
    densecorr::vtk::toPolyData(c.target), (directory / "target.vtp").string());
  writeLandmarks(c.landmarks, (directory / "landmarks.json").string());
  writeGroundTruth(c.truth, c.target, (directory / "ground_truth.csv").string());
  densecorr::vtk::writePolyData(
    densecorr::vtk::mappingPolyData(c.source, c.sourceToTarget, "Target"),
    (directory / "exact" / "source_to_target.vtp").string());
  densecorr::vtk::writePolyData(
    densecorr::vtk::mappingPolyData(c.target, c.targetToSource, "Source"),
    (directory / "exact" / "target_to_source.vtp").string());
}
} // namespace

int runSuite(const std::vector<std::string>& args)
{
  const CommandLine line(args, {"output", "size"}, {});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional().front() + "'"};
  }
  const bool full = line.choice("size", {"small", "full"}, "small") == "full";
  StagedOutput output(line.required("output"), StagedOutput::Kind::Directory);
  const auto suite = generateSuite(full ? SuiteSize::Full : SuiteSize::Small);
  for (const SuiteCase& c : suite)
  {
    writeCase(c, output.staging() / c.name);
  }
  output.commit();
  std::cout << "case        genus  source vertices  target vertices  landmarks  paths\n";
  for (const SuiteCase& c : suite)
  {
    std::cout << c.name << std::string(12 - std::min<std::size_t>(c.name.size(), 11), ' ')
              << c.genus << "      " << c.source.vertexCount() << "             "
              << c.target.vertexCount() << "             " << c.landmarks.landmarks.size()
              << "         " << c.landmarks.closedPaths.size() << "\n  " << c.description << "\n";
  }
  return 0;
}

} // namespace densecorr::app
