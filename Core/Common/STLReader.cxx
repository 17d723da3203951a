// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/STLReader.h"

#include "MeshFileParsing.h"

#include <array>
#include <cctype>
#include <cstring>
#include <functional>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace densecorr
{

namespace
{
using detail::Tokens;

constexpr std::size_t headerBytes = 84;
constexpr std::size_t facetBytes = 50;

using Corner = std::array<double, 3>;

struct CornerHash
{
  std::size_t operator()(const Corner& corner) const
  {
    std::size_t seed = 0;
    for (double x : corner)
    {
      seed ^= std::hash<double>()(x) + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
    }
    return seed;
  }
};

/// Merges exactly equal corners into points numbered in order of first
/// appearance, as vtkSTLReader's default merging (vtkMergePoints) does; a
/// triangle whose merged corners coincide is dropped, as there.
class SoupMerger
{
public:
  void addTriangle(const Corner corners[3])
  {
    long long ids[3];
    for (int i = 0; i < 3; ++i)
    {
      // +0.0 turns -0.0 into 0.0: they compare equal and must hash alike.
      const Corner key = {corners[i][0] + 0.0, corners[i][1] + 0.0, corners[i][2] + 0.0};
      const auto [it, inserted] = index_.emplace(key, static_cast<int>(points_.size() / 3));
      if (inserted)
      {
        points_.insert(points_.end(), corners[i].begin(), corners[i].end());
      }
      ids[i] = it->second;
    }
    if (ids[0] != ids[1] && ids[0] != ids[2] && ids[1] != ids[2])
    {
      triangles_.add(ids[0], ids[1], ids[2]);
    }
  }

  TriangleMesh take()
  {
    TriangleMesh mesh;
    mesh.points.resize(static_cast<Eigen::Index>(points_.size() / 3), 3);
    for (std::size_t i = 0; i < points_.size(); ++i)
    {
      mesh.points(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) = points_[i];
    }
    mesh.triangles = triangles_.take();
    return mesh;
  }

private:
  std::unordered_map<Corner, int, CornerHash> index_;
  std::vector<double> points_;
  detail::TriangleList triangles_;
};

bool hostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <typename T>
T loadLittleEndian(const char* bytes)
{
  unsigned char copy[sizeof(T)];
  std::memcpy(copy, bytes, sizeof(T));
  if (!hostIsLittleEndian())
  {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
    {
      std::swap(copy[i], copy[sizeof(T) - 1 - i]);
    }
  }
  T value;
  std::memcpy(&value, copy, sizeof(T));
  return value;
}

TriangleMesh readBinary(const std::string& data, const std::string& name, std::size_t count)
{
  SoupMerger merger;
  for (std::size_t t = 0; t < count; ++t)
  {
    // 12 bytes of normal (ignored), three corners of 12 bytes, 2 attribute bytes.
    const char* facet = data.data() + headerBytes + t * facetBytes + 12;
    Corner corners[3];
    for (int i = 0; i < 3; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double value = loadLittleEndian<float>(facet + 12 * i + 4 * c);
        if (!std::isfinite(value))
        {
          throw Error(name + ": triangle " + std::to_string(t) + " has a non-finite coordinate (" +
            detail::describeNonFinite(value) + ")");
        }
        corners[i][c] = value;
      }
    }
    merger.addTriangle(corners);
  }
  return merger.take();
}

std::string lower(std::string_view word)
{
  std::string result(word);
  for (char& c : result)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return result;
}

/// The ascii STL grammar, fed one line at a time; its state is the record
/// that it expects next.
class AsciiParser
{
public:
  AsciiParser(const std::string& name, const detail::Lines& lines)
    : name_(name)
    , lines_(lines)
  {
  }

  void feed(std::string_view line)
  {
    Tokens tokens(line);
    const std::string keyword = lower(tokens.next());
    if (keyword.empty())
    {
      return;
    }
    switch (state_)
    {
      case Solid:
        if (keyword != "solid")
        {
          fail("expected 'solid', found '" + keyword + "'");
        }
        anySolid_ = true;
        state_ = Facet;
        break;
      case Facet:
        if (keyword == "facet")
        {
          state_ = Loop;
        }
        else if (keyword == "endsolid")
        {
          state_ = Solid;
        }
        else if (keyword != "color")
        {
          fail("expected 'facet' or 'endsolid', found '" + keyword + "'");
        }
        break;
      case Loop:
        if (keyword != "outer" || lower(tokens.next()) != "loop")
        {
          fail("expected 'outer loop', found '" + std::string(line) + "'");
        }
        state_ = Vertex;
        corner_ = 0;
        break;
      case Vertex:
        readVertex(keyword, tokens);
        break;
      case EndLoop:
        if (keyword != "endloop")
        {
          fail("expected 'endloop' after three vertices, found '" + keyword + "'");
        }
        state_ = EndFacet;
        break;
      case EndFacet:
        endFacet(keyword);
        break;
    }
  }

  TriangleMesh finish()
  {
    static const char* const expected[] = {
      "solid", "facet", "outer loop", "vertex", "endloop", "endfacet"};
    if (state_ != Solid || !anySolid_)
    {
      throw Error(name_ + ": truncated: the file ends after " + std::to_string(facets_) +
        " facets, while expecting '" +
        (state_ == Facet ? std::string("facet' or 'endsolid") : std::string(expected[state_])) +
        "'");
    }
    return merger_.take();
  }

private:
  enum State
  {
    Solid,
    Facet,
    Loop,
    Vertex,
    EndLoop,
    EndFacet
  };

  [[noreturn]] void fail(const std::string& what) const
  {
    std::ostringstream message;
    message << name_ << ":" << lines_.number() << ": " << what;
    throw Error(message.str());
  }

  void readVertex(const std::string& keyword, Tokens& tokens)
  {
    if (keyword != "vertex")
    {
      fail("expected 'vertex', found '" + keyword + "'");
    }
    for (int c = 0; c < 3; ++c)
    {
      double& value = corners_[corner_][c];
      if (!detail::parseDouble(tokens.next(), value))
      {
        fail("facet " + std::to_string(facets_) + ": a vertex needs three coordinates");
      }
      if (!std::isfinite(value))
      {
        fail("facet " + std::to_string(facets_) + " has a non-finite coordinate (" +
          detail::describeNonFinite(value) + ")");
      }
    }
    if (!tokens.atEnd())
    {
      fail("facet " + std::to_string(facets_) + ": a vertex has more than three coordinates");
    }
    if (++corner_ == 3)
    {
      state_ = EndLoop;
    }
  }

  void endFacet(const std::string& keyword)
  {
    if (keyword != "endfacet")
    {
      fail("expected 'endfacet', found '" + keyword + "'");
    }
    merger_.addTriangle(corners_);
    ++facets_;
    if (facets_ > detail::maxMeshElements)
    {
      fail("more triangles than densecorr can index");
    }
    state_ = Facet;
  }

  const std::string& name_;
  const detail::Lines& lines_;
  State state_ = Solid;
  SoupMerger merger_;
  Corner corners_[3];
  int corner_ = 0;
  long long facets_ = 0;
  bool anySolid_ = false;
};

TriangleMesh readAscii(const std::string& data, const std::string& name)
{
  detail::Lines lines(data, detail::afterByteOrderMark(data));
  AsciiParser parser(name, lines);
  std::string_view line;
  while (lines.next(line))
  {
    parser.feed(line);
  }
  return parser.finish();
}

/// Whether the file reads as text beginning with "solid": binary files whose
/// 80-byte header begins with "solid" hold non-text bytes soon after.
bool looksLikeAscii(const std::string& data)
{
  std::size_t start = detail::afterByteOrderMark(data);
  while (start < data.size() && detail::isSpace(data[start]))
  {
    ++start;
  }
  if (data.size() - start < 5 || lower(std::string_view(data).substr(start, 5)) != "solid")
  {
    return false;
  }
  const std::size_t probe = std::min<std::size_t>(data.size(), 1024);
  for (std::size_t i = 0; i < probe; ++i)
  {
    const auto c = static_cast<unsigned char>(data[i]);
    if (c < 32 && !detail::isSpace(static_cast<char>(c)))
    {
      return false;
    }
  }
  return true;
}

TriangleMesh parseSTL(const std::string& data, const std::string& name)
{
  const std::size_t size = data.size();
  if (size >= headerBytes)
  {
    const auto count = loadLittleEndian<std::uint32_t>(data.data() + 80);
    const unsigned long long expected =
      headerBytes + static_cast<unsigned long long>(count) * facetBytes;
    if (size == expected)
    {
      return readBinary(data, name, count);
    }
    if (!looksLikeAscii(data))
    {
      const std::size_t room = (size - headerBytes) / facetBytes;
      if (size < expected)
      {
        throw Error(name + ": truncated: the binary STL header promises " + std::to_string(count) +
          " triangles (" + std::to_string(expected) + " bytes), the file has " +
          std::to_string(size) + " bytes, room for " + std::to_string(room));
      }
      throw Error(name + ": trailing bytes: the binary STL header promises " +
        std::to_string(count) + " triangles (" + std::to_string(expected) +
        " bytes), the file has " + std::to_string(size) + " bytes");
    }
  }
  if (looksLikeAscii(data))
  {
    return readAscii(data, name);
  }
  throw Error(name + ": truncated: a binary STL needs at least 84 bytes, the file has " +
    std::to_string(size) + " (and it is not an ascii STL: it does not begin with 'solid')");
}
} // namespace

TriangleMesh readSTL(std::istream& in, const std::string& name)
{
  return detail::guardMemory(name, [&] { return parseSTL(detail::readAll(in), name); });
}

TriangleMesh readSTL(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return parseSTL(detail::readFile(fileName), fileName); });
}

} // namespace densecorr
