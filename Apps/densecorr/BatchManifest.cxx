// SPDX-License-Identifier: GPL-3.0-or-later
#include "BatchManifest.h"

#include "densecorr/Mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace densecorr::app
{

namespace
{
namespace fs = std::filesystem;

std::string trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  const auto last = text.find_last_not_of(" \t\r");
  return first == std::string::npos ? "" : text.substr(first, last - first + 1);
}

std::vector<std::string> fields(const std::string& line)
{
  std::vector<std::string> values;
  std::istringstream row(line);
  for (std::string value; std::getline(row, value, ',');)
  {
    values.push_back(trimmed(value));
  }
  if (!line.empty() && line.back() == ',')
  {
    values.emplace_back();
  }
  return values;
}

/// The column of each header name (lower case), -1 for those absent.
std::map<std::string, int> columnsOf(
  const std::vector<std::string>& header, const std::string& where)
{
  std::map<std::string, int> columns = {{"mesh", -1}, {"landmarks", -1}, {"id", -1}};
  for (std::size_t c = 0; c < header.size(); ++c)
  {
    std::string name = header[c];
    std::transform(name.begin(), name.end(), name.begin(),
      [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (columns.count(name))
    {
      columns[name] = static_cast<int>(c);
    }
  }
  if (columns["mesh"] < 0 || columns["landmarks"] < 0)
  {
    throw Error(where +
      ": the header must name the columns mesh and landmarks (and id, "
      "optionally), e.g. \"mesh,landmarks,id\"");
  }
  return columns;
}

/// An id names a directory of the output: one plain name, nothing else.
void requireDirectoryName(const std::string& id, const std::string& where)
{
  const bool plain = !id.empty() && id != "." && id != ".." && id.front() != '.' &&
    std::none_of(id.begin(), id.end(),
      [](unsigned char c) { return c == '/' || c == '\\' || std::iscntrl(c); });
  if (!plain)
  {
    throw Error(where + ": the id \"" + id +
      "\" cannot name an output directory: give a plain name, without '/', not starting with '.'");
  }
}

BatchTarget targetOf(const std::vector<std::string>& row, std::map<std::string, int>& columns,
  const fs::path& base, const std::string& where)
{
  BatchTarget target;
  target.where = where;
  const auto path = [&](const std::string& column)
  {
    const std::string value = row[columns[column]];
    if (value.empty())
    {
      throw Error(where + ": the " + column + " is empty");
    }
    const fs::path given(value);
    return (given.is_absolute() ? given : base / given).lexically_normal().string();
  };
  target.mesh = path("mesh");
  target.landmarks = path("landmarks");
  target.id = columns["id"] >= 0 ? row[columns["id"]] : "";
  if (target.id.empty())
  {
    target.id = fs::path(target.mesh).stem().string();
  }
  requireDirectoryName(target.id, where);
  return target;
}
} // namespace

std::vector<BatchTarget> readBatchManifest(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw Error(fileName + ": cannot be read");
  }
  std::vector<BatchTarget> targets;
  std::map<std::string, int> columns;
  std::vector<std::string> header;
  std::map<std::string, std::string> whereOfId;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0)
    {
      line.erase(0, 3);
    }
    const std::string where = fileName + ":" + std::to_string(number);
    if (trimmed(line).empty())
    {
      continue;
    }
    if (header.empty())
    {
      header = fields(line);
      columns = columnsOf(header, where);
      continue;
    }
    const auto row = fields(line);
    if (row.size() != header.size())
    {
      throw Error(where + ": " + std::to_string(row.size()) + " fields, the header has " +
        std::to_string(header.size()));
    }
    targets.push_back(targetOf(row, columns, fs::path(fileName).parent_path(), where));
    const auto [earlier, isNew] = whereOfId.emplace(targets.back().id, where);
    if (!isNew)
    {
      throw Error(where + ": the id \"" + targets.back().id + "\" is " + earlier->second +
        "'s too: each target's outputs need a name of their own");
    }
  }
  if (targets.empty())
  {
    throw Error(fileName + ": names no target (a header, then a row per target)");
  }
  return targets;
}

} // namespace densecorr::app
