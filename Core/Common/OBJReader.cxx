// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/OBJReader.h"

#include "MeshFileParsing.h"

#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
using detail::Tokens;

/// A face corner that refers to a vertex not yet read: checked at the end.
struct ForwardReference
{
  long long face;
  int line;
  long long index; // 1-based, as in the file
};

class OBJParser
{
public:
  OBJParser(const std::string& data, std::string name)
    : data_(data)
    , name_(std::move(name))
  {
  }

  TriangleMesh parse()
  {
    detail::Lines lines(data_, detail::afterByteOrderMark(data_));
    std::string_view physical;
    std::string joined;
    while (lines.next(physical))
    {
      line_ = lines.number();
      std::string_view line = physical;
      // A line ending in a backslash continues on the next one.
      if (endsWithBackslash(line))
      {
        joined.assign(line.substr(0, line.find_last_of('\\')));
        while (lines.next(physical))
        {
          joined += ' ';
          if (!endsWithBackslash(physical))
          {
            joined += physical;
            break;
          }
          joined += physical.substr(0, physical.find_last_of('\\'));
        }
        line = joined;
      }
      const auto hash = line.find('#');
      if (hash != std::string_view::npos)
      {
        line = line.substr(0, hash);
      }
      Tokens tokens(line);
      const std::string_view command = tokens.next();
      if (command == "v")
      {
        readVertex(tokens);
      }
      else if (command == "f")
      {
        readFace(tokens);
      }
      // vt, vn, vp, g, o, s, usemtl, mtllib, l, p and anything else: not geometry
      // densecorr uses.
    }
    const long long vertexCount = static_cast<long long>(points_.size() / 3);
    for (const ForwardReference& reference : forward_)
    {
      if (reference.index > vertexCount)
      {
        line_ = reference.line;
        fail("face " + std::to_string(reference.face) + " refers to vertex " +
          std::to_string(reference.index) + " (1-based) of " + std::to_string(vertexCount));
      }
    }
    TriangleMesh mesh;
    mesh.points.resize(static_cast<Eigen::Index>(vertexCount), 3);
    for (std::size_t i = 0; i < points_.size(); ++i)
    {
      mesh.points(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = points_[i];
    }
    mesh.triangles = triangles_.take();
    return mesh;
  }

private:
  static bool endsWithBackslash(std::string_view line)
  {
    while (!line.empty() && detail::isSpace(line.back()))
    {
      line.remove_suffix(1);
    }
    return !line.empty() && line.back() == '\\';
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    std::ostringstream message;
    message << name_ << ":" << line_ << ": " << what;
    throw Error(message.str());
  }

  void readVertex(Tokens& tokens)
  {
    const long long vertex = static_cast<long long>(points_.size() / 3);
    if (vertex >= detail::maxMeshElements)
    {
      fail("more vertices than densecorr can index");
    }
    double xyz[3];
    for (double& value : xyz)
    {
      if (!detail::parseDouble(tokens.next(), value))
      {
        fail("vertex " + std::to_string(vertex) + " needs three coordinates");
      }
      if (!std::isfinite(value))
      {
        fail(detail::nonFiniteMessage(vertex, value));
      }
    }
    // An optional w, or colours some writers add: not part of the position.
    points_.insert(points_.end(), xyz, xyz + 3);
  }

  void readFace(Tokens& tokens)
  {
    const long long vertexCount = static_cast<long long>(points_.size() / 3);
    polygon_.clear();
    for (std::string_view corner = tokens.next(); !corner.empty(); corner = tokens.next())
    {
      // i, i/t, i//n or i/t/n: only i is used, t and n must be integers if given.
      const std::size_t slash = corner.find('/');
      long long index = 0;
      if (!detail::parseInteger(corner.substr(0, slash), index) || index == 0)
      {
        fail("face " + std::to_string(faces_) + ": '" + std::string(corner) +
          "' is not a vertex reference (1-based, or negative counting back)");
      }
      if (slash != std::string_view::npos)
      {
        std::string_view rest = corner.substr(slash + 1);
        const std::size_t second = rest.find('/');
        long long ignored = 0;
        const std::string_view texture = rest.substr(0, second);
        const std::string_view normal =
          second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
        const bool textureOk = texture.empty() ? second != std::string_view::npos
                                               : detail::parseInteger(texture, ignored);
        const bool normalOk = second == std::string_view::npos ||
          (normal.find('/') == std::string_view::npos && detail::parseInteger(normal, ignored));
        if (!textureOk || !normalOk)
        {
          fail("face " + std::to_string(faces_) + ": '" + std::string(corner) +
            "' is not a corner (i, i/t, i//n or i/t/n)");
        }
      }
      if (index < 0)
      {
        // Relative: -1 is the latest vertex read.
        if (-index > vertexCount)
        {
          fail("face " + std::to_string(faces_) + " refers to vertex " + std::to_string(index) +
            " (relative) with only " + std::to_string(vertexCount) + " vertices before it");
        }
        polygon_.push_back(vertexCount + index);
      }
      else
      {
        if (index > vertexCount)
        {
          if (index > detail::maxMeshElements)
          {
            fail("face " + std::to_string(faces_) + " refers to vertex " + std::to_string(index) +
              " (1-based), more than densecorr can index");
          }
          forward_.push_back({faces_, line_, index});
        }
        polygon_.push_back(index - 1);
      }
    }
    if (polygon_.size() < 3)
    {
      fail("face " + std::to_string(faces_) + " has " + std::to_string(polygon_.size()) +
        " corners, at least 3 are needed");
    }
    triangles_.addFan(polygon_, polygon_.size());
    if (static_cast<long long>(triangles_.size()) > detail::maxMeshElements)
    {
      fail("more triangles than densecorr can index");
    }
    ++faces_;
  }

  const std::string& data_;
  std::string name_;
  int line_ = 0;
  long long faces_ = 0;
  std::vector<double> points_;
  std::vector<long long> polygon_;
  std::vector<ForwardReference> forward_;
  detail::TriangleList triangles_;
};
} // namespace

TriangleMesh readOBJ(std::istream& in, const std::string& name)
{
  return detail::guardMemory(name, [&] { return OBJParser(detail::readAll(in), name).parse(); });
}

TriangleMesh readOBJ(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return OBJParser(detail::readFile(fileName), fileName).parse(); });
}

} // namespace densecorr
