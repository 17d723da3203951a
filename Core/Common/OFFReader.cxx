// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/OFFReader.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
/// Yields the non-empty, comment-free lines of an OFF file with their numbers.
class OFFLines
{
public:
  OFFLines(std::istream& in, std::string name)
    : in_(in)
    , name_(std::move(name))
  {
  }

  std::istringstream next(const char* expected)
  {
    std::string line;
    while (std::getline(in_, line))
    {
      ++number_;
      const auto hash = line.find('#');
      if (hash != std::string::npos)
      {
        line.erase(hash);
      }
      if (line.find_first_not_of(" \t\r") != std::string::npos)
      {
        return std::istringstream(line);
      }
    }
    fail(std::string("unexpected end of file, expected ") + expected);
    return {};
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    std::ostringstream message;
    message << name_ << ":" << number_ << ": " << what;
    throw Error(message.str());
  }

private:
  std::istream& in_;
  std::string name_;
  int number_ = 0;
};
} // namespace

TriangleMesh readOFF(std::istream& in, const std::string& name)
{
  OFFLines lines(in, name);
  auto header = lines.next("the OFF header");
  std::string keyword;
  header >> keyword;
  long long counts[3] = {-1, -1, -1};
  if (keyword == "OFF")
  {
    header >> counts[0] >> counts[1] >> counts[2];
    if (!header)
    {
      // The counts may also stand on the next line.
      auto countLine = lines.next("vertex, face and edge counts");
      countLine >> counts[0] >> counts[1] >> counts[2];
    }
  }
  else if (keyword.size() > 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0)
  {
    lines.fail("'" + keyword + "' files are not supported: only plain OFF is");
  }
  else
  {
    lines.fail("not an OFF file: the header is '" + keyword + "', expected 'OFF'");
  }
  if (counts[0] < 0 || counts[1] < 0)
  {
    lines.fail("expected non-negative vertex and face counts after OFF");
  }

  TriangleMesh mesh;
  mesh.points.resize(counts[0], 3);
  for (long long i = 0; i < counts[0]; ++i)
  {
    auto line = lines.next("a vertex");
    line >> mesh.points(i, 0) >> mesh.points(i, 1) >> mesh.points(i, 2);
    if (!line)
    {
      lines.fail("vertex " + std::to_string(i) + " needs three coordinates");
    }
  }
  std::vector<Eigen::Vector3i> triangles;
  triangles.reserve(counts[1]);
  for (long long f = 0; f < counts[1]; ++f)
  {
    auto line = lines.next("a face");
    int corners = 0;
    line >> corners;
    if (!line || corners < 3)
    {
      lines.fail("face " + std::to_string(f) + " needs at least 3 corners");
    }
    std::vector<int> polygon(corners);
    for (int& index : polygon)
    {
      line >> index;
      if (!line)
      {
        lines.fail("face " + std::to_string(f) + " lists fewer than " + std::to_string(corners) +
          " corners");
      }
      if (index < 0 || index >= counts[0])
      {
        lines.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
          " of " + std::to_string(counts[0]));
      }
    }
    for (int k = 1; k + 1 < corners; ++k)
    {
      triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
    }
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  }
  return mesh;
}

TriangleMesh readOFF(const std::string& fileName)
{
  std::ifstream in(fileName);
  if (!in)
  {
    throw Error(fileName + ": cannot open file");
  }
  return readOFF(in, fileName);
}

} // namespace densecorr
