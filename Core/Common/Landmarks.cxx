// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/Landmarks.h"

#include "LandmarkFormat.h"
#include "LandmarkJson.h"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

namespace densecorr
{

namespace
{
using Json = nlohmann::json;

using detail::fail;
using detail::formatName;
using detail::formatVersion;
using detail::inQuotes;
using detail::numberText;

using detail::parseJson;
using detail::shortText;

constexpr double weightTolerance = 1e-6;
constexpr const char* weightToleranceText = "1e-6";
} // namespace

std::string detail::shortText(const Json& value)
{
  constexpr std::size_t maxLength = 40;
  std::string text = value.dump();
  if (text.size() > maxLength)
  {
    text = text.substr(0, maxLength - 3) + "...";
  }
  return text;
}

namespace
{
/// Finds the first key repeated within one JSON object: nlohmann::json
/// keeps only the last value, which would hide an error. A SAX pass of its
/// own: nlohmann's parser with a callback scans the enclosing array at every
/// object's end, quadratic in the number of landmarks (27 s for 100k).
class DuplicateKeyFinder : public nlohmann::json_sax<Json>
{
public:
  /// Where the repeated key is: object keys and array indices from the root.
  std::vector<std::string> path;
  std::string repeatedKey;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& name) override
  {
    Frame& object = stack_.back();
    object.key = name;
    if (!object.keys.insert(name).second && repeatedKey.empty())
    {
      repeatedKey = name;
      for (std::size_t i = 0; i + 1 < stack_.size(); ++i)
      {
        path.push_back(stack_[i].isArray ? std::to_string(stack_[i].index) : stack_[i].key);
      }
    }
    return true;
  }
  /// Syntax errors are left to the parse that builds the document.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override
  {
    return false;
  }

private:
  struct Frame
  {
    bool isArray;
    int index;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack_;

  bool value()
  {
    if (!stack_.empty() && stack_.back().isArray)
    {
      ++stack_.back().index;
    }
    return true;
  }
  bool open(bool isArray)
  {
    value();
    stack_.push_back({isArray, -1, {}, {}});
    return true;
  }
  bool close()
  {
    stack_.pop_back();
    return true;
  }
};

/// How messages name landmark i: by its name when it has a usable one.
std::string landmarkLabel(const Json& landmarks, std::size_t i)
{
  if (i < landmarks.size() && landmarks[i].is_object())
  {
    const auto name = landmarks[i].find("name");
    if (name != landmarks[i].end() && name->is_string() && !name->get<std::string>().empty())
    {
      return "landmark " + inQuotes(name->get<std::string>());
    }
  }
  return "landmark " + std::to_string(i);
}

std::string describePath(const Json& document, const std::vector<std::string>& path)
{
  const auto landmarks = document.find("landmarks");
  const auto isIndex = [](const std::string& step)
  { return std::all_of(step.begin(), step.end(), [](char c) { return c >= '0' && c <= '9'; }); };
  if (path.size() >= 2 && path[0] == "landmarks" && isIndex(path[1]) &&
    landmarks != document.end() && landmarks->is_array())
  {
    std::string where = landmarkLabel(*landmarks, std::stoul(path[1]));
    if (path.size() >= 3)
    {
      where += " (" + path[2] + ")";
    }
    return where;
  }
  std::string pointer;
  for (const std::string& step : path)
  {
    pointer += "/" + step;
  }
  return pointer.empty() ? std::string() : "at " + pointer;
}

/// A landmark file nests four levels deep; anything far deeper is hostile,
/// and nlohmann's recursive dump() (used for messages) would overflow the
/// stack on it. Checked on the raw text, before anything is built from it.
void requireShallowNesting(const std::string& text, const std::string& fileName)
{
  constexpr int maxDepth = 64;
  int depth = 0;
  int line = 1;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c == '\n')
    {
      ++line;
    }
    if (inString)
    {
      if (c == '\\')
      {
        ++i;
      }
      else if (c == '"')
      {
        inString = false;
      }
    }
    else if (c == '"')
    {
      inString = true;
    }
    else if ((c == '[' || c == '{') && ++depth > maxDepth)
    {
      fail(fileName, "line " + std::to_string(line),
        "arrays and objects nested more than " + std::to_string(maxDepth) +
          " levels deep (a landmark file needs 4)");
    }
    else if (c == ']' || c == '}')
    {
      --depth;
    }
  }
}

} // namespace

Json detail::parseJson(const std::string& text, const std::string& fileName)
{
  requireShallowNesting(text, fileName);
  Json document;
  try
  {
    document = Json::parse(text);
  }
  catch (const Json::exception& error)
  {
    // A syntax error (with line and column) or a number too large for a
    // double. Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    const std::string what = error.what();
    const auto end = what.find("] ");
    fail(
      fileName, "", "not valid JSON: " + (end == std::string::npos ? what : what.substr(end + 2)));
  }
  DuplicateKeyFinder finder;
  Json::sax_parse(text, &finder);
  if (!finder.repeatedKey.empty())
  {
    fail(fileName, describePath(document, finder.path),
      "duplicate key " + inQuotes(finder.repeatedKey));
  }
  return document;
}

namespace
{
void requireKnownKeys(const Json& object, const std::vector<std::string>& known,
  const std::string& fileName, const std::string& where)
{
  for (const auto& item : object.items())
  {
    if (std::find(known.begin(), known.end(), item.key()) == known.end())
    {
      std::string expected;
      for (const std::string& key : known)
      {
        expected += (expected.empty() ? "" : ", ") + key;
      }
      fail(fileName, where, "unknown key " + inQuotes(item.key()) + " (expected " + expected + ")");
    }
  }
}

void checkHeader(const Json& document, const std::string& fileName)
{
  if (!document.is_object())
  {
    fail(fileName, "", "expected a JSON object at the top level, got " + shortText(document));
  }
  requireKnownKeys(
    document, {"format", "version", "landmarks", "closed_paths", "open_paths"}, fileName, "");
  const auto format = document.find("format");
  if (format == document.end())
  {
    fail(fileName, "", "missing key \"format\" (expected " + inQuotes(formatName) + ")");
  }
  if (*format != formatName)
  {
    fail(
      fileName, "", "\"format\" is " + shortText(*format) + ", expected " + inQuotes(formatName));
  }
  const auto version = document.find("version");
  if (version == document.end())
  {
    fail(fileName, "", "missing key \"version\" (expected " + std::to_string(formatVersion) + ")");
  }
  if (!version->is_number_integer() || *version != formatVersion)
  {
    fail(fileName, "",
      "\"version\" is " + shortText(*version) + ", expected " + std::to_string(formatVersion) +
        " (the version this densecorr reads)");
  }
}

/// Reads key `key` of a location as a 0-based index.
int readIndex(
  const Json& location, const char* key, const std::string& fileName, const std::string& where)
{
  const Json& value = location.at(key);
  // The parser stores non-negative integers as unsigned, everything else not.
  if (!value.is_number_unsigned())
  {
    fail(
      fileName, where, inQuotes(key) + " must be a non-negative integer, got " + shortText(value));
  }
  const auto index = value.get<std::uint64_t>();
  if (index > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
  {
    fail(fileName, where, inQuotes(key) + " " + shortText(value) + " is too large");
  }
  return static_cast<int>(index);
}

/// Reads key `key` of a location as three numbers. They are finite: JSON has
/// no NaN or infinity, and the parser rejects numbers that overflow a double.
Eigen::Vector3d readTriple(
  const Json& location, const char* key, const std::string& fileName, const std::string& where)
{
  const Json& value = location.at(key);
  const bool valid = value.is_array() && value.size() == 3 &&
    std::all_of(value.begin(), value.end(), [](const Json& x) { return x.is_number(); });
  if (!valid)
  {
    fail(
      fileName, where, inQuotes(key) + " must be an array of 3 numbers, got " + shortText(value));
  }
  return {value[0].get<double>(), value[1].get<double>(), value[2].get<double>()};
}

void checkWeights(
  const Eigen::Vector3d& weights, const std::string& fileName, const std::string& where)
{
  for (int k = 0; k < 3; ++k)
  {
    if (weights[k] < 0.0 || weights[k] > 1.0)
    {
      fail(fileName, where,
        "barycentric weight " + std::to_string(k) + " is " + numberText(weights[k]) +
          ", outside [0, 1]");
    }
  }
  const double sum = weights.sum();
  if (std::abs(sum - 1.0) > weightTolerance)
  {
    fail(fileName, where,
      "barycentric weights sum to " + numberText(sum) + ", expected 1 (within " +
        weightToleranceText + ")");
  }
}

LandmarkLocation readLocation(
  const Json& location, const std::string& fileName, const std::string& where)
{
  const std::string oneOf =
    "exactly one of \"vertex\", \"face\" (with \"barycentric\") or \"point\"";
  if (!location.is_object())
  {
    fail(fileName, where, "expected an object with " + oneOf + ", got " + shortText(location));
  }
  requireKnownKeys(location, {"vertex", "face", "barycentric", "point"}, fileName, where);
  std::vector<std::string> given;
  for (const char* key : {"vertex", "face", "point"})
  {
    if (location.contains(key))
    {
      given.push_back(inQuotes(key));
    }
  }
  if (given.size() != 1)
  {
    fail(fileName, where,
      (given.empty() ? std::string("no location") : given[0] + " and " + given[1] + " both given") +
        ": expected " + oneOf);
  }
  LandmarkLocation result;
  if (location.contains("face") != location.contains("barycentric"))
  {
    fail(fileName, where,
      location.contains("face") ? "\"face\" needs \"barycentric\""
                                : "\"barycentric\" is only allowed with \"face\"");
  }
  if (location.contains("vertex"))
  {
    result.kind = LandmarkLocation::Kind::Vertex;
    result.surface.vertex = readIndex(location, "vertex", fileName, where);
  }
  else if (location.contains("face"))
  {
    result.kind = LandmarkLocation::Kind::Face;
    result.surface.triangle = readIndex(location, "face", fileName, where);
    result.surface.barycentric = readTriple(location, "barycentric", fileName, where);
    checkWeights(result.surface.barycentric, fileName, where);
  }
  else
  {
    result.kind = LandmarkLocation::Kind::Point;
    result.point = readTriple(location, "point", fileName, where);
  }
  return result;
}

std::vector<Landmark> readLandmarkList(const Json& document, const std::string& fileName)
{
  const auto list = document.find("landmarks");
  if (list == document.end())
  {
    fail(fileName, "", "missing key \"landmarks\"");
  }
  if (!list->is_array())
  {
    fail(fileName, "", "\"landmarks\" must be an array of landmarks, got " + shortText(*list));
  }
  if (list->empty())
  {
    fail(fileName, "", "\"landmarks\" is empty: a landmark file needs at least one landmark");
  }
  std::vector<Landmark> landmarks;
  std::unordered_map<std::string, std::size_t> indexOfName;
  for (std::size_t i = 0; i < list->size(); ++i)
  {
    const Json& entry = (*list)[i];
    const std::string where = landmarkLabel(*list, i);
    if (!entry.is_object())
    {
      fail(fileName, where,
        "expected an object with keys name, source, target, got " + shortText(entry));
    }
    requireKnownKeys(entry, {"name", "source", "target"}, fileName, where);
    for (const char* key : {"name", "source", "target"})
    {
      if (!entry.contains(key))
      {
        fail(fileName, where, "missing key " + inQuotes(key));
      }
    }
    const Json& name = entry.at("name");
    if (!name.is_string() || name.get<std::string>().empty())
    {
      fail(fileName, where, "\"name\" must be a non-empty string, got " + shortText(name));
    }
    Landmark landmark;
    landmark.name = name.get<std::string>();
    const auto [earlier, isNew] = indexOfName.emplace(landmark.name, i);
    if (!isNew)
    {
      fail(fileName, where,
        "duplicate \"name\": landmarks " + std::to_string(earlier->second) + " and " +
          std::to_string(i) + " are both called " + inQuotes(landmark.name));
    }
    landmark.source = readLocation(entry.at("source"), fileName, where + " (source)");
    landmark.target = readLocation(entry.at("target"), fileName, where + " (target)");
    landmarks.push_back(std::move(landmark));
  }
  return landmarks;
}

using NameIndex = std::unordered_map<std::string, int>;

/// The two kinds of paths a landmark file gives.
enum class PathKind
{
  Closed,
  Open
};

std::vector<int> readPath(const Json& path, PathKind kind, const LandmarkFile& file,
  const NameIndex& names, const std::string& where)
{
  if (!path.is_array())
  {
    fail(file.fileName, where, "expected an array of landmark names, got " + shortText(path));
  }
  std::vector<int> indices;
  // Where each landmark stands in this path, so that a repeat is found in one pass.
  std::unordered_map<int, std::size_t> entryOf;
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    const std::string entry = "entry " + std::to_string(k);
    if (!path[k].is_string())
    {
      fail(file.fileName, where, entry + " must be a landmark name, got " + shortText(path[k]));
    }
    const std::string& name = path[k].get_ref<const std::string&>();
    const auto found = names.find(name);
    if (found == names.end())
    {
      fail(file.fileName, where, entry + " names " + inQuotes(name) + ", which is not a landmark");
    }
    const int index = found->second;
    const auto [earlier, isNew] = entryOf.emplace(index, k);
    if (!isNew)
    {
      fail(file.fileName, where,
        "landmark " + inQuotes(name) + " appears twice (entries " +
          std::to_string(earlier->second) + " and " + std::to_string(k) +
          "); a landmark may appear at most once within a path");
    }
    indices.push_back(index);
  }
  if (kind == PathKind::Closed && indices.size() < 3)
  {
    fail(file.fileName, where,
      "has " + std::to_string(indices.size()) +
        " landmarks, a closed path needs at least 3 (with 2, its segments A-B and B-A would be "
        "one geodesic walked twice)");
  }
  return indices;
}

/// The paths under `closed_paths` or `open_paths`, none when the key is
/// absent; open paths are checked against the closed ones by the caller.
std::vector<std::vector<int>> readPaths(
  const Json& document, PathKind kind, const LandmarkFile& file)
{
  const char* key = kind == PathKind::Closed ? "closed_paths" : "open_paths";
  const auto paths = document.find(key);
  if (paths == document.end())
  {
    return {};
  }
  if (!paths->is_array())
  {
    fail(file.fileName, "",
      inQuotes(key) + " must be an array of paths (arrays of landmark names), got " +
        shortText(*paths));
  }
  NameIndex names;
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    names.emplace(file.landmarks[i].name, static_cast<int>(i));
  }
  const std::string kindName = kind == PathKind::Closed ? "closed path " : "open path ";
  std::vector<std::vector<int>> result;
  for (std::size_t j = 0; j < paths->size(); ++j)
  {
    result.push_back(readPath((*paths)[j], kind, file, names, kindName + std::to_string(j)));
  }
  return result;
}

} // namespace

namespace
{
/// Each open path's landmarks in range and each once, at least 2 of them.
void requireWellFormedOpenPaths(const std::vector<std::vector<int>>& openPaths,
  const std::vector<std::string>& names, const std::string& fileName,
  const std::vector<std::string>& where)
{
  const int count = static_cast<int>(names.size());
  for (std::size_t j = 0; j < openPaths.size(); ++j)
  {
    const std::vector<int>& path = openPaths[j];
    std::unordered_map<int, std::size_t> entryOf;
    for (std::size_t k = 0; k < path.size(); ++k)
    {
      if (path[k] < 0 || path[k] >= count)
      {
        fail(fileName, where[j],
          "entry " + std::to_string(k) + " is landmark index " + std::to_string(path[k]) +
            ", but there are " + std::to_string(count) + " landmarks");
      }
      const auto [earlier, isNew] = entryOf.emplace(path[k], k);
      if (!isNew)
      {
        fail(fileName, where[j],
          "landmark " + inQuotes(names[path[k]]) + " appears twice (entries " +
            std::to_string(earlier->second) + " and " + std::to_string(k) +
            "); a landmark may appear at most once within a path");
      }
    }
    if (path.size() < 2)
    {
      fail(fileName, where[j],
        "has " + std::to_string(path.size()) +
          " landmarks, an open path needs at least 2 (where it starts, and its tip)");
    }
  }
}

/// For each landmark, the first closed path through it (-1: none). A caller
/// that built the paths itself (the cutter's input) may hand any index.
std::vector<int> firstClosedPathAt(const std::vector<std::vector<int>>& closedPaths,
  const std::vector<std::string>& names, const std::string& fileName)
{
  std::vector<int> closedOf(names.size(), -1);
  for (std::size_t c = closedPaths.size(); c-- > 0;)
  {
    for (const int index : closedPaths[c])
    {
      if (index < 0 || index >= static_cast<int>(names.size()))
      {
        fail(fileName, "closed path " + std::to_string(c),
          "landmark index " + std::to_string(index) + ", but there are " +
            std::to_string(names.size()) + " landmarks");
      }
      closedOf[index] = static_cast<int>(c);
    }
  }
  return closedOf;
}

/// Open paths form trees hanging off the closed paths: each starts on a
/// closed path or an earlier open path, and no other of its landmarks is on
/// another path.
void requireTreesOfOpenPaths(const std::vector<std::vector<int>>& openPaths,
  const std::vector<int>& closedOf, const std::vector<std::string>& names,
  const std::string& fileName, const std::vector<std::string>& where)
{
  const auto name = [&](int index) { return inQuotes(names[index]); };
  // The open paths through each landmark, in order.
  std::vector<std::vector<std::size_t>> openAt(names.size());
  for (std::size_t j = 0; j < openPaths.size(); ++j)
  {
    for (const int index : openPaths[j])
    {
      openAt[index].push_back(j);
    }
  }
  for (std::size_t j = 0; j < openPaths.size(); ++j)
  {
    const std::vector<int>& path = openPaths[j];
    if (closedOf[path[0]] < 0 && openAt[path[0]].front() == j)
    {
      fail(fileName, where[j],
        "starts at " + name(path[0]) +
          ", which is on no closed path and no earlier open path: an open path starts on the "
          "closed paths or on an open path before it");
    }
    for (std::size_t k = 1; k < path.size(); ++k)
    {
      const std::string entry = "entry " + std::to_string(k) + ", " + name(path[k]) + ",";
      const std::string rule =
        ": only an open path's first landmark may be on another path (open paths form trees "
        "hanging off the closed paths)";
      if (closedOf[path[k]] >= 0)
      {
        fail(fileName, where[j],
          entry + " is on closed path " + std::to_string(closedOf[path[k]]) + rule);
      }
      // On an earlier open path it is an error here, even as that one's
      // start (which would then be on a closed path or on a yet earlier
      // open path); a later open path may start here, which is how the tree
      // branches, and one that has it elsewhere is an error there.
      const std::size_t first = openAt[path[k]].front();
      if (first < j)
      {
        fail(fileName, where[j], entry + " is on " + where[first] + " too" + rule);
      }
    }
  }
}
} // namespace

void checkOpenPaths(const std::vector<std::vector<int>>& closedPaths,
  const std::vector<std::vector<int>>& openPaths, const std::vector<std::string>& names,
  const std::string& fileName, const std::vector<std::string>& where)
{
  if (openPaths.empty())
  {
    return;
  }
  if (closedPaths.empty())
  {
    fail(fileName, where[0],
      "there is no closed path: an open path (a slit) starts at a landmark on a closed path, so "
      "open paths need at least one");
  }
  requireWellFormedOpenPaths(openPaths, names, fileName, where);
  requireTreesOfOpenPaths(
    openPaths, firstClosedPathAt(closedPaths, names, fileName), names, fileName, where);
}

const char* sideName(Side side)
{
  return side == Side::Source ? "source" : "target";
}

bool sameLocation(const LandmarkLocation& a, const LandmarkLocation& b)
{
  if (a.kind != b.kind)
  {
    return false;
  }
  switch (a.kind)
  {
    case LandmarkLocation::Kind::Vertex:
      return a.surface.vertex == b.surface.vertex;
    case LandmarkLocation::Kind::Face:
      return a.surface.triangle == b.surface.triangle &&
        a.surface.barycentric == b.surface.barycentric;
    case LandmarkLocation::Kind::Point:
      break;
  }
  return a.point == b.point;
}

bool sameSide(const LandmarkFile& a, const LandmarkFile& b, Side side)
{
  return a.landmarks.size() == b.landmarks.size() && a.closedPaths == b.closedPaths &&
    a.openPaths == b.openPaths &&
    std::equal(a.landmarks.begin(), a.landmarks.end(), b.landmarks.begin(),
      [side](const Landmark& x, const Landmark& y)
      { return x.name == y.name && sameLocation(x.on(side), y.on(side)); });
}

int LandmarkFile::indexOf(const std::string& name) const
{
  const auto found = std::find_if(
    landmarks.begin(), landmarks.end(), [&](const Landmark& l) { return l.name == name; });
  return found == landmarks.end() ? -1 : static_cast<int>(found - landmarks.begin());
}

std::vector<bool> LandmarkFile::boundaryLandmarks() const
{
  std::vector<bool> onPath(landmarks.size(), false);
  for (const auto* paths : {&closedPaths, &openPaths})
  {
    for (const std::vector<int>& path : *paths)
    {
      for (const int index : path)
      {
        onPath[index] = true;
      }
    }
  }
  return onPath;
}

LandmarkFile parseLandmarks(const std::string& json, const std::string& fileName)
{
  const Json document = parseJson(json, fileName);
  checkHeader(document, fileName);
  LandmarkFile file;
  file.fileName = fileName;
  file.landmarks = readLandmarkList(document, fileName);
  file.closedPaths = readPaths(document, PathKind::Closed, file);
  file.openPaths = readPaths(document, PathKind::Open, file);
  std::vector<std::string> names;
  for (const Landmark& landmark : file.landmarks)
  {
    names.push_back(landmark.name);
  }
  std::vector<std::string> where;
  for (std::size_t j = 0; j < file.openPaths.size(); ++j)
  {
    where.push_back("open path " + std::to_string(j));
  }
  checkOpenPaths(file.closedPaths, file.openPaths, names, fileName, where);
  return file;
}

std::string detail::readLandmarkText(const std::string& fileName)
{
  std::error_code error;
  if (std::filesystem::is_directory(fileName, error))
  {
    throw Error(fileName + ": is a directory, not a landmark file");
  }
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw Error(fileName + ": cannot open file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

LandmarkFile readLandmarks(const std::string& fileName)
{
  return parseLandmarks(detail::readLandmarkText(fileName), fileName);
}

} // namespace densecorr
