// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * What the mesh readers (OFF, PLY, STL, OBJ) share, private to Core/Common:
 * reading a whole stream into memory, a UTF-8 byte order mark, text lines
 * and their tokens, locale-independent number parsing, and the conversion of
 * std::bad_alloc / std::length_error into a densecorr::Error naming the file.
 *
 * Every reader works on the whole file held in memory: its size is then known
 * exactly, so that counts in a header can be checked against the bytes that
 * could hold them before anything is allocated from them.
 */
#ifndef densecorr_MeshFileParsing_h
#define densecorr_MeshFileParsing_h

#include "densecorr/Mesh.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <istream>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace densecorr::detail
{

/// Everything left in `in`, read in chunks (the stream need not be seekable).
inline std::string readAll(std::istream& in)
{
  std::string data;
  // A seekable stream says how much is left: read it in one go.
  const std::istream::pos_type start = in.tellg();
  if (start != std::istream::pos_type(-1) && in.seekg(0, std::ios::end))
  {
    const std::istream::pos_type end = in.tellg();
    in.seekg(start);
    if (end != std::istream::pos_type(-1) && end >= start)
    {
      data.resize(static_cast<std::size_t>(end - start));
      in.read(data.data(), static_cast<std::streamsize>(data.size()));
      data.resize(static_cast<std::size_t>(in.gcount()));
      if (in.eof() || in.peek() == std::char_traits<char>::eof())
      {
        return data;
      }
    }
  }
  in.clear();
  char chunk[1 << 16];
  while (in.read(chunk, sizeof(chunk)) || in.gcount() > 0)
  {
    data.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  return data;
}

/// The contents of a file; Error if it cannot be opened.
inline std::string readFile(const std::string& fileName)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw Error(fileName + ": cannot open file");
  }
  return readAll(in);
}

/// Runs read() and reports running out of memory as an Error naming the file.
template <typename Read>
auto guardMemory(const std::string& name, Read&& read) -> decltype(read())
{
  try
  {
    return read();
  }
  catch (const std::bad_alloc&)
  {
    throw Error(name +
      ": out of memory while reading it (is the file damaged, or larger than "
      "this machine can hold?)");
  }
  catch (const std::length_error&)
  {
    throw Error(name + ": out of memory while reading it (a size in the file is too large)");
  }
}

/// Where the data begins after a UTF-8 byte order mark, if there is one.
inline std::size_t afterByteOrderMark(std::string_view data)
{
  return data.size() >= 3 && data.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
}

inline bool isSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

/// The whitespace-separated tokens of a line, one at a time.
class Tokens
{
public:
  explicit Tokens(std::string_view text)
    : text_(text)
  {
  }

  /// The next token, empty at the end.
  std::string_view next()
  {
    std::size_t begin = 0;
    while (begin < text_.size() && isSpace(text_[begin]))
    {
      ++begin;
    }
    std::size_t end = begin;
    while (end < text_.size() && !isSpace(text_[end]))
    {
      ++end;
    }
    const std::string_view token = text_.substr(begin, end - begin);
    text_.remove_prefix(end);
    return token;
  }

  bool atEnd() const
  {
    for (char c : text_)
    {
      if (!isSpace(c))
      {
        return false;
      }
    }
    return true;
  }

  /// How many tokens are left (without consuming them).
  std::size_t remaining() const
  {
    Tokens copy(text_);
    std::size_t count = 0;
    while (!copy.next().empty())
    {
      ++count;
    }
    return count;
  }

  std::string_view rest() const { return text_; }

private:
  std::string_view text_;
};

/// The lines of a text held in memory, numbered from 1.
class Lines
{
public:
  explicit Lines(std::string_view text, std::size_t start = 0)
    : text_(text)
    , position_(start)
  {
  }

  /// The next line without its end of line; false at the end of the text.
  bool next(std::string_view& line)
  {
    if (position_ >= text_.size())
    {
      return false;
    }
    const std::size_t end = text_.find('\n', position_);
    const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(position_, stop - position_);
    if (!line.empty() && line.back() == '\r')
    {
      line.remove_suffix(1);
    }
    position_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }

  int number() const { return number_; }
  /// Where the next line begins.
  std::size_t position() const { return position_; }

private:
  std::string_view text_;
  std::size_t position_;
  int number_ = 0;
};

/// Parses a whole token as a double, locale-independently; accepts a leading
/// '+', and nan/inf (which the callers then reject by name).
inline bool parseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error == std::errc::result_out_of_range && end == token.data() + token.size())
  {
    // 1e999 is read as infinity, 1e-999 as zero, so the finiteness check names it.
    const bool negative = token.front() == '-';
    std::size_t e = token.find_first_of("eE");
    const bool tiny = e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
    value = tiny ? (negative ? -0.0 : 0.0)
                 : (negative ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity());
    return true;
  }
  return error == std::errc() && end == token.data() + token.size();
}

/// Parses a whole token as a signed integer (a leading '+' allowed).
inline bool parseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

/// How a non-finite coordinate reads in messages.
inline std::string describeNonFinite(double value)
{
  return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
}

/// "vertex 10 has a non-finite coordinate (nan)"
inline std::string nonFiniteMessage(long long vertex, double value)
{
  return "vertex " + std::to_string(vertex) + " has a non-finite coordinate (" +
    describeNonFinite(value) + ")";
}

/// Triangles gathered as a flat list, then handed over as the mesh's matrix.
class TriangleList
{
public:
  /// Adds the fan of a polygon from its first corner, in order (FORMATS.md).
  template <typename Corners>
  void addFan(const Corners& corners, std::size_t count)
  {
    for (std::size_t k = 1; k + 1 < count; ++k)
    {
      add(corners[0], corners[k], corners[k + 1]);
    }
  }

  void add(long long a, long long b, long long c)
  {
    flat_.push_back(static_cast<int>(a));
    flat_.push_back(static_cast<int>(b));
    flat_.push_back(static_cast<int>(c));
  }

  std::size_t size() const { return flat_.size() / 3; }

  Triangles take()
  {
    Triangles triangles(static_cast<Eigen::Index>(size()), 3);
    for (std::size_t t = 0; t < size(); ++t)
    {
      triangles.row(static_cast<Eigen::Index>(t)) << flat_[3 * t], flat_[3 * t + 1],
        flat_[3 * t + 2];
    }
    std::vector<int>().swap(flat_);
    return triangles;
  }

private:
  std::vector<int> flat_;
};

/// The most points or triangles a TriangleMesh can index.
constexpr long long maxMeshElements = std::numeric_limits<int>::max();

} // namespace densecorr::detail

#endif
