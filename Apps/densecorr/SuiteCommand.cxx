// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr suite: writes the benchmark pairs with exact ground truth.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Suite.h"

#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include <vtkPolyData.h>

#include <filesystem>
#include <iomanip>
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
  "torus (genus 1, non-isometric warp, 4 closed paths), sheet_bend (a disk, bent and\n"
  "stretched), blobby (genus 0, CGAL's blobby remeshed twice and warped), eight (genus 2,\n"
  "CGAL's eight remeshed twice and warped, 4 closed paths), limb_bend (a capsule limb\n"
  "bent at the elbow: a pose), bulges (the blobby with three local bulges: its\n"
  "proportions changed) and limb_thick (the limb's upper arm stretched, its forearm\n"
  "thickened). small: a few thousand vertices per mesh; full: 4 to 16 times more.\n"
  "'densecorr benchmark' maps and measures them. The listing's truth deviation bounds\n"
  "how far the ground truth may be from the correspondence of the shared surface (over\n"
  "sqrt(area); 0: exact).\n";

SuiteCaseFiles writeSuiteCase(const SuiteCase& c, const std::filesystem::path& directory)
{
  const SuiteCaseFiles files{directory / "source.vtp", directory / "target.vtp",
    directory / "landmarks.json", directory / "ground_truth.csv"};
  std::filesystem::create_directories(directory / "exact");
  densecorr::vtk::writePolyData(densecorr::vtk::toPolyData(c.source), files.source.string());
  densecorr::vtk::writePolyData(densecorr::vtk::toPolyData(c.target), files.target.string());
  writeLandmarks(c.landmarks, files.landmarks.string());
  writeGroundTruth(c.truth, c.target, files.groundTruth.string());
  densecorr::vtk::writePolyData(
    densecorr::vtk::schema::mappingPolyData(c.source, c.sourceToTarget, "Target"),
    (directory / "exact" / "source_to_target.vtp").string());
  densecorr::vtk::writePolyData(
    densecorr::vtk::schema::mappingPolyData(c.target, c.targetToSource, "Source"),
    (directory / "exact" / "target_to_source.vtp").string());
  return files;
}

SuiteSize suiteSize(const CommandLine& line)
{
  return line.choice("size", {"small", "full"}, "small") == "full" ? SuiteSize::Full
                                                                   : SuiteSize::Small;
}

int runSuite(const std::vector<std::string>& args)
{
  const CommandLine line(args, {"output", "size"}, {});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional().front() + "'"};
  }
  StagedOutput output(line.required("output"), StagedOutput::Kind::Directory);
  const auto suite = generateSuite(suiteSize(line));
  for (const SuiteCase& c : suite)
  {
    writeSuiteCase(c, output.staging() / c.name);
  }
  output.commit();
  std::cout << std::left << std::setw(12) << "case" << std::right << std::setw(6) << "genus"
            << std::setw(17) << "source vertices" << std::setw(17) << "target vertices"
            << std::setw(11) << "landmarks" << std::setw(7) << "paths" << std::setw(17)
            << "truth deviation\n";
  for (const SuiteCase& c : suite)
  {
    std::cout << std::left << std::setw(12) << c.name << std::right << std::setw(6) << c.genus
              << std::setw(17) << c.source.vertexCount() << std::setw(17) << c.target.vertexCount()
              << std::setw(11) << c.landmarks.landmarks.size() << std::setw(7)
              << c.landmarks.closedPaths.size() << std::setw(16) << std::setprecision(2)
              << c.truthDeviation << "\n  " << c.description << "\n";
  }
  return 0;
}

} // namespace densecorr::app
