// SPDX-License-Identifier: GPL-3.0-or-later
// writeLandmarks(): Landmarks.h's files written the way FORMATS.md shows them.
#include "densecorr/Landmarks.h"

#include "LandmarkFormat.h"
#include "densecorr/FileWriting.h"

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

namespace densecorr
{

namespace
{
using detail::fail;
using detail::formatName;
using detail::formatVersion;
using detail::inQuotes;

using OrderedJson = nlohmann::ordered_json;

OrderedJson locationJson(const LandmarkLocation& location)
{
  const auto triple = [](const Eigen::Vector3d& x) {
    return OrderedJson::array({x[0], x[1], x[2]});
  };
  if (location.kind == LandmarkLocation::Kind::Vertex)
  {
    return {{"vertex", location.surface.vertex}};
  }
  if (location.kind == LandmarkLocation::Kind::Face)
  {
    return {
      {"face", location.surface.triangle}, {"barycentric", triple(location.surface.barycentric)}};
  }
  return {{"point", triple(location.point)}};
}

/// One path per line, its landmarks by name; `kind` names it in messages.
void writePaths(std::ostringstream& text, const std::vector<std::vector<int>>& paths,
  const LandmarkFile& file, const std::string& kind, const std::string& fileName)
{
  for (std::size_t j = 0; j < paths.size(); ++j)
  {
    OrderedJson names = OrderedJson::array();
    for (const int index : paths[j])
    {
      if (index < 0 || index >= static_cast<int>(file.landmarks.size()))
      {
        fail(fileName, kind + " " + std::to_string(j),
          "refers to landmark index " + std::to_string(index) + ", but there are " +
            std::to_string(file.landmarks.size()) + " landmarks");
      }
      names.push_back(file.landmarks[index].name);
    }
    text << (j == 0 ? "\n    " : ",\n    ") << names.dump();
  }
  text << (paths.empty() ? "]" : "\n  ]");
}

/// The file's text: one landmark and one path per line, like FORMATS.md.
/// `open_paths` only when there are any, so that a file without them is
/// written as before they existed.
std::string landmarkText(const LandmarkFile& file, const std::string& fileName)
{
  std::ostringstream text;
  text << "{\n  \"format\": " << inQuotes(formatName) << ",\n  \"version\": " << formatVersion
       << ",\n  \"landmarks\": [";
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    const Landmark& landmark = file.landmarks[i];
    const OrderedJson entry = {{"name", landmark.name}, {"source", locationJson(landmark.source)},
      {"target", locationJson(landmark.target)}};
    text << (i == 0 ? "\n    " : ",\n    ") << entry.dump();
  }
  text << "\n  ],\n  \"closed_paths\": [";
  writePaths(text, file.closedPaths, file, "closed path", fileName);
  if (!file.openPaths.empty())
  {
    text << ",\n  \"open_paths\": [";
    writePaths(text, file.openPaths, file, "open path", fileName);
  }
  text << "\n}\n";
  return text.str();
}

} // namespace

std::string formatLandmarks(const LandmarkFile& file, const std::string& fileName)
{
  const std::string text = landmarkText(file, fileName);
  // Reading the text back applies every rule of the format (the open paths'
  // too, checkOpenPaths) before a byte is written, so a file
  // densecorr writes is always one it reads.
  parseLandmarks(text, fileName);
  return text;
}

void writeLandmarks(const LandmarkFile& file, const std::string& fileName)
{
  replaceWholeFile(fileName, formatLandmarks(file, fileName));
}

} // namespace densecorr
