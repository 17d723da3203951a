// SPDX-License-Identifier: GPL-3.0-or-later
// Where a command takes the landmarks of a source/target pair from: one
// densecorr landmark file (--landmarks L.json), or a file per mesh
// (--source-landmarks A --target-landmarks B: 3D Slicer markups, .fcsv or
// CSV, FORMATS.md), paired by label.
#ifndef densecorr_app_LandmarkInputs_h
#define densecorr_app_LandmarkInputs_h

#include "CommandLine.h"

#include "densecorr/Landmarks.h"

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace densecorr::app
{

class LandmarkInputs
{
public:
  /// Which ways of giving the landmarks a command takes.
  enum class Forms
  {
    EitherForm, ///< --landmarks, or the per-mesh pair
    PerMeshOnly ///< the per-mesh pair only
  };
  /// The options that name landmark files.
  static const std::set<std::string> options;

  /// Checks the command line's landmark options before any work: exactly
  /// one of the forms, both halves of a pair, and per-mesh files whose
  /// names tell their format; a UsageError otherwise.
  LandmarkInputs(const CommandLine& line, Forms forms);

  /// Whether the landmarks come as a file per mesh.
  bool perMesh() const { return !sourceFile_.empty(); }
  /// The densecorr landmark file (when not perMesh()).
  const std::string& landmarkFile() const { return landmarkFile_; }
  /// The files given, each with its option, as requireDistinctFiles() takes them.
  std::vector<std::pair<std::string, std::string>> files() const;
  /// How report.json names the landmarks: the file's name, or for a file
  /// per mesh {"source": A, "target": B}.
  nlohmann::json reportValue() const;
  /// The per-mesh files read and paired; densecorr::Error naming the file
  /// at fault. Only when perMesh().
  LandmarkFile readPair() const;

private:
  std::string landmarkFile_;
  std::string sourceFile_;
  std::string targetFile_;
};

} // namespace densecorr::app

#endif
