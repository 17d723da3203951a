// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr landmarks convert: per-mesh landmark files (3D Slicer, CSV) made
// one densecorr landmark file.
#include "CommandLine.h"
#include "Commands.h"
#include "LandmarkInputs.h"
#include "Output.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"

#include <nlohmann/json.hpp>

#include <vtkPolyData.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace densecorr::app
{

const char* const landmarksUsage =
  "usage: densecorr landmarks convert --source-landmarks A --target-landmarks B --output L.json\n"
  "       densecorr landmarks convert --landmarks L.json --side source|target [--mesh MESH]\n"
  "                                   --output A.mrk.json|A.csv\n"
  "\n"
  "Pairs the landmarks of a file per mesh by label and writes them as one densecorr\n"
  "landmark file, as `densecorr map --landmarks` reads it: each landmark a point, snapped\n"
  "to its mesh when used, and each closed curve a closed path. A and B may be 3D Slicer\n"
  "markups (.mrk.json: point lists and closed curves, in LPS or RAS), 3D Slicer's .fcsv,\n"
  "or CSV with a header name,x,y,z (FORMATS.md); meshes are taken as LPS.\n"
  "The other way round, writes one side of a densecorr landmark file as that mesh's\n"
  "landmarks: 3D Slicer markups (.mrk.json, LPS: the closed paths as closed curves) or\n"
  "CSV (no closed paths), by the output's name. MESH, that side's mesh, places vertex and\n"
  "face locations (and snaps points onto it); without it, only point locations can be\n"
  "written.\n"
  "The output appears only when the whole command succeeds; an existing one is replaced\n"
  "only when it is a landmark file of its kind.\n";

namespace
{
/// Whether `text` reads as a landmark file of the destination's kind.
bool isLandmarkFile(const std::string& text, const std::string& destination)
{
  if (const auto perMesh = meshLandmarkFormatOf(destination))
  {
    try
    {
      parseMeshLandmarks(text, *perMesh, destination);
      return true;
    }
    catch (const Error&)
    {
      return false;
    }
  }
  const auto existing = nlohmann::json::parse(text, nullptr, false);
  return existing.is_object() && existing.value("format", "") == "densecorr-landmarks";
}

/// An existing file at the destination is replaced only when it is a
/// landmark file of its kind (an earlier conversion): anything else there
/// is the user's, and never lost to a mistyped --output.
void requireReplaceableLandmarkFile(const std::string& destination)
{
  std::error_code error;
  if (!std::filesystem::is_regular_file(destination, error))
  {
    return;
  }
  std::ifstream in(destination, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!isLandmarkFile(text.str(), destination))
  {
    throw Error(destination + ": exists and is not a " +
      (meshLandmarkFormatOf(destination) ? "landmark file of its kind"
                                         : "densecorr landmark file") +
      "; nothing was done. Give a new file name, or a landmark file (which is replaced)");
  }
}

/// --landmarks L.json --side S [--mesh M]: side S of L.json as that mesh's
/// landmarks, in the format the destination's name gives.
std::string oneSideText(const CommandLine& line, const std::string& destination)
{
  const auto format = meshLandmarkFormatOf(destination);
  if (!format || *format == MeshLandmarkFormat::SlicerFcsv)
  {
    throw UsageError{"--output '" + destination + "': one mesh's landmarks are written as " +
      ".mrk.json (3D Slicer markups) or .csv"};
  }
  const std::string sideName = line.choice("side", {"source", "target"}, "");
  if (sideName.empty())
  {
    throw UsageError{
      "--side source|target: which side of " + line.required("landmarks") + " to write"};
  }
  const Side side = sideName == "source" ? Side::Source : Side::Target;
  const LandmarkFile file = readLandmarks(line.required("landmarks"));
  const std::string meshFile = line.value("mesh", "");
  std::optional<TriangleMesh> mesh;
  if (!meshFile.empty())
  {
    mesh = densecorr::vtk::toTriangleMesh(densecorr::vtk::readMesh(meshFile), meshFile);
  }
  return formatMeshLandmarks(
    meshLandmarksOf(file, side, mesh ? &*mesh : nullptr, meshFile.empty() ? "--mesh" : meshFile),
    *format, destination);
}

int convertOneSide(const CommandLine& line, const std::string& destination)
{
  if (line.has("source-landmarks") || line.has("target-landmarks"))
  {
    throw UsageError{"--landmarks L.json or --source-landmarks/--target-landmarks, not both"};
  }
  std::vector<std::pair<std::string, std::string>> inputs = {
    {"--landmarks", line.required("landmarks")}};
  if (line.has("mesh"))
  {
    inputs.emplace_back("--mesh", line.value("mesh", ""));
  }
  requireDistinctFiles(inputs, {{"--output", destination}});
  requireReplaceableLandmarkFile(destination);
  const std::string text = oneSideText(line, destination);
  StagedOutput output(destination, StagedOutput::Kind::File);
  output.writeText("", text);
  output.commit();
  std::cout << output.shownName() << ": the " << line.value("side", "") << " landmarks of "
            << line.value("landmarks", "") << "\n";
  return 0;
}
} // namespace

int runLandmarks(const std::vector<std::string>& args)
{
  if (args.empty() || args[0] != "convert")
  {
    throw UsageError{
      args.empty() ? "expected a subcommand: convert" : "unknown subcommand '" + args[0] + "'"};
  }
  const CommandLine line(std::vector<std::string>(args.begin() + 1, args.end()),
    {"source-landmarks", "target-landmarks", "landmarks", "side", "mesh", "output"}, {});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional()[0] + "'"};
  }
  const std::string destination = line.required("output");
  if (line.has("landmarks"))
  {
    return convertOneSide(line, destination);
  }
  if (line.has("side") || line.has("mesh"))
  {
    throw UsageError{"--side and --mesh go with --landmarks L.json"};
  }
  const LandmarkInputs landmarks(line, LandmarkInputs::Forms::PerMeshOnly);
  requireDistinctFiles(landmarks.files(), {{"--output", destination}});
  requireReplaceableLandmarkFile(destination);
  const LandmarkFile paired = landmarks.readPair();
  StagedOutput output(destination, StagedOutput::Kind::File);
  output.writeText("", formatLandmarks(paired, output.shownName()));
  output.commit();
  std::cout << output.shownName() << ": " << paired.landmarks.size()
            << " landmarks, closed paths: " << paired.closedPaths.size() << "\n";
  return 0;
}

} // namespace densecorr::app
