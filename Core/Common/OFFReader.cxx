// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/OFFReader.h"

#include "MeshFileParsing.h"

#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
using detail::Tokens;

// The fewest bytes a vertex ("0 0 0\n") and a face ("3 0 1 2\n") can take:
// counts in the header beyond what the file can hold are rejected at once.
constexpr long long minVertexBytes = 6;
constexpr long long minFaceBytes = 8;

/// Yields the non-empty, comment-free lines of an OFF file with their numbers.
class OFFLines
{
public:
  OFFLines(std::string_view text, std::size_t start, std::string name)
    : lines_(text, start)
    , name_(std::move(name))
  {
  }

  Tokens next(const char* expected)
  {
    std::string_view line;
    while (lines_.next(line))
    {
      const auto hash = line.find('#');
      if (hash != std::string_view::npos)
      {
        line = line.substr(0, hash);
      }
      Tokens tokens(line);
      if (!tokens.atEnd())
      {
        return tokens;
      }
    }
    fail(std::string("unexpected end of file, expected ") + expected);
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    std::ostringstream message;
    message << name_ << ":" << lines_.number() << ": " << what;
    throw Error(message.str());
  }

private:
  detail::Lines lines_;
  std::string name_;
};

/// Reads up to three counts from `tokens` into `counts`; how many were there.
/// Fails on a token that is not an integer.
int readCounts(Tokens& tokens, long long counts[3], const OFFLines& lines)
{
  int read = 0;
  for (std::string_view token = tokens.next(); !token.empty(); token = tokens.next())
  {
    if (read == 3 || !detail::parseInteger(token, counts[read]))
    {
      lines.fail(
        "expected vertex, face and (optionally) edge counts, found '" + std::string(token) + "'");
    }
    ++read;
  }
  return read;
}

struct OFFCounts
{
  long long vertices;
  long long faces;
};

/// The header: the keyword and the counts, checked against the file's size
/// before anything is allocated from them.
OFFCounts readHeader(OFFLines& lines, std::size_t textSize)
{
  auto header = lines.next("the OFF header");
  const std::string keyword(header.next());
  long long counts[3] = {-1, -1, 0};
  if (keyword == "OFF")
  {
    // "OFF V F E", "OFF V F" or the counts on a line of their own.
    int read = readCounts(header, counts, lines);
    if (read == 0)
    {
      auto countLine = lines.next("vertex, face and edge counts");
      read = readCounts(countLine, counts, lines);
    }
    if (read < 2)
    {
      lines.fail("expected vertex and face counts after OFF");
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
  const long long vertexCount = counts[0];
  const long long faceCount = counts[1];
  if (vertexCount < 0 || faceCount < 0)
  {
    lines.fail("expected non-negative vertex and face counts after OFF");
  }
  const long long bytes = static_cast<long long>(textSize);
  if (vertexCount > detail::maxMeshElements || vertexCount > bytes / minVertexBytes ||
    faceCount > bytes / minFaceBytes ||
    vertexCount * minVertexBytes + faceCount * minFaceBytes > bytes)
  {
    lines.fail("truncated or damaged: the header promises " + std::to_string(vertexCount) +
      " vertices and " + std::to_string(faceCount) + " faces, more than the " +
      std::to_string(bytes) + " bytes of the file can hold");
  }
  return {vertexCount, faceCount};
}

void readVertices(OFFLines& lines, long long vertexCount, TriangleMesh& mesh)
{
  mesh.points.resize(vertexCount, 3);
  for (long long i = 0; i < vertexCount; ++i)
  {
    auto line = lines.next("a vertex");
    for (int c = 0; c < 3; ++c)
    {
      const std::string_view token = line.next();
      double& value = mesh.points(i, c);
      if (token.empty() || !detail::parseDouble(token, value))
      {
        lines.fail("vertex " + std::to_string(i) + " needs three coordinates");
      }
      if (!std::isfinite(value))
      {
        lines.fail(detail::nonFiniteMessage(i, value));
      }
    }
  }
}

/// Face `f`'s corner indices into `polygon`, checked against the vertices.
void readFace(OFFLines& lines, long long f, long long vertexCount, std::vector<long long>& polygon)
{
  auto line = lines.next("a face");
  long long corners = 0;
  if (!detail::parseInteger(line.next(), corners) || corners < 3)
  {
    lines.fail("face " + std::to_string(f) + " needs at least 3 corners");
  }
  // A face's corners stand on its line: a count beyond its tokens is wrong,
  // and nothing is allocated from it.
  if (static_cast<unsigned long long>(corners) > line.remaining())
  {
    lines.fail(
      "face " + std::to_string(f) + " lists fewer than " + std::to_string(corners) + " corners");
  }
  polygon.resize(static_cast<std::size_t>(corners));
  for (long long& index : polygon)
  {
    if (!detail::parseInteger(line.next(), index))
    {
      lines.fail("face " + std::to_string(f) + " has a corner that is not a vertex index");
    }
    if (index < 0 || index >= vertexCount)
    {
      lines.fail("face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
        " of " + std::to_string(vertexCount));
    }
  }
}

TriangleMesh parseOFF(const std::string& text, const std::string& name)
{
  OFFLines lines(text, detail::afterByteOrderMark(text), name);
  const OFFCounts counts = readHeader(lines, text.size());

  TriangleMesh mesh;
  readVertices(lines, counts.vertices, mesh);
  detail::TriangleList triangles;
  std::vector<long long> polygon;
  for (long long f = 0; f < counts.faces; ++f)
  {
    readFace(lines, f, counts.vertices, polygon);
    triangles.addFan(polygon, polygon.size());
    if (static_cast<long long>(triangles.size()) > detail::maxMeshElements)
    {
      lines.fail("more triangles than densecorr can index");
    }
  }
  mesh.triangles = triangles.take();
  return mesh;
}
} // namespace

TriangleMesh readOFF(std::istream& in, const std::string& name)
{
  return detail::guardMemory(name, [&] { return parseOFF(detail::readAll(in), name); });
}

TriangleMesh readOFF(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return parseOFF(detail::readFile(fileName), fileName); });
}

} // namespace densecorr
