// SPDX-License-Identifier: GPL-3.0-or-later
#include "LandmarkInputs.h"

#include "densecorr/MarkupsLandmarks.h"

namespace densecorr::app
{

const std::set<std::string> LandmarkInputs::options = {
  "landmarks", "source-landmarks", "target-landmarks"};

namespace
{
const std::string perMeshForm = "--source-landmarks A --target-landmarks B";

/// The value of a per-mesh option, whose name must tell its format.
std::string perMeshFile(const CommandLine& line, const std::string& option)
{
  const std::string file = line.required(option);
  if (!densecorr::meshLandmarkFormatOf(file))
  {
    const bool json = file.size() >= 5 && file.compare(file.size() - 5, 5, ".json") == 0;
    throw UsageError{"--" + option + " '" + file +
      "' is not a landmark file densecorr reads: its name must end in " + meshLandmarkEndings +
      (json ? " (a densecorr landmark file, for both meshes, goes to --landmarks)" : "")};
  }
  return file;
}
} // namespace

LandmarkInputs::LandmarkInputs(const CommandLine& line, Forms forms)
{
  const bool json = line.has("landmarks");
  const bool source = line.has("source-landmarks");
  const bool target = line.has("target-landmarks");
  if (json && (source || target))
  {
    throw UsageError{
      "give the landmarks either as --landmarks L.json or as " + perMeshForm + ", not both"};
  }
  if (source != target)
  {
    throw UsageError{std::string(source ? "--source-landmarks needs --target-landmarks"
                                        : "--target-landmarks needs --source-landmarks") +
      ": a landmark file for each mesh"};
  }
  if (!source && !json)
  {
    throw UsageError{forms == Forms::PerMeshOnly
        ? "options --source-landmarks and --target-landmarks are required"
        : "the landmarks are required: --landmarks L.json, or " + perMeshForm};
  }
  if (json)
  {
    landmarkFile_ = line.required("landmarks");
    return;
  }
  sourceFile_ = perMeshFile(line, "source-landmarks");
  targetFile_ = perMeshFile(line, "target-landmarks");
}

std::vector<std::pair<std::string, std::string>> LandmarkInputs::files() const
{
  if (perMesh())
  {
    return {{"--source-landmarks", sourceFile_}, {"--target-landmarks", targetFile_}};
  }
  return {{"--landmarks", landmarkFile_}};
}

nlohmann::json LandmarkInputs::reportValue() const
{
  if (perMesh())
  {
    return {{"source", sourceFile_}, {"target", targetFile_}};
  }
  return landmarkFile_;
}

LandmarkFile LandmarkInputs::readPair() const
{
  return densecorr::readLandmarkPair(sourceFile_, targetFile_);
}

} // namespace densecorr::app
