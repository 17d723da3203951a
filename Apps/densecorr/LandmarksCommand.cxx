// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr landmarks convert: per-mesh landmark files (3D Slicer, CSV) made
// one densecorr landmark file.
#include "CommandLine.h"
#include "Commands.h"
#include "LandmarkInputs.h"
#include "Output.h"

#include "densecorr/Landmarks.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace densecorr::app
{

const char* const landmarksUsage =
  "usage: densecorr landmarks convert --source-landmarks A --target-landmarks B --output L.json\n"
  "\n"
  "Pairs the landmarks of a file per mesh by label and writes them as one densecorr\n"
  "landmark file, as `densecorr map --landmarks` reads it: each landmark a point, snapped\n"
  "to its mesh when used, and each closed curve a closed path. A and B may be 3D Slicer\n"
  "markups (.mrk.json: point lists and closed curves, in LPS or RAS), 3D Slicer's .fcsv,\n"
  "or CSV with a header name,x,y,z (FORMATS.md); meshes are taken as LPS.\n"
  "L.json appears only when the whole command succeeds; an existing L.json is replaced\n"
  "only when it is a densecorr landmark file.\n";

namespace
{
/// An existing file at the destination is replaced only when it is a
/// densecorr landmark file (an earlier conversion): anything else there is
/// the user's, and never lost to a mistyped --output.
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
  const auto existing = nlohmann::json::parse(text.str(), nullptr, false);
  if (!existing.is_object() || existing.value("format", "") != "densecorr-landmarks")
  {
    throw Error(destination +
      ": exists and is not a densecorr landmark file; nothing was done. Give a new file name, or "
      "a densecorr landmark file (which is replaced)");
  }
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
    {"source-landmarks", "target-landmarks", "output"}, {});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional()[0] + "'"};
  }
  const LandmarkInputs landmarks(line, LandmarkInputs::Forms::PerMeshOnly);
  const std::string destination = line.required("output");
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
