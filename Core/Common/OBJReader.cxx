// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/OBJReader.h"

#include "MeshFileParsing.h"

#include <charconv>
#include <optional>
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

/// The shortest text that reads back as `value`: two texture coordinates a
/// message calls different never print alike.
std::string shortest(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

/// A face corner naming a texture coordinate: `t` of `i/t` or `i/t/n`.
struct TextureCorner
{
  long long vertex;  // 0-based
  long long texture; // 0-based, resolved from `given`; may be out of range
  long long given;   // as in the file: 1-based, or negative counting back
  long long face;
  int line;
};

/// The texture coordinates of an OBJ file as it is read: its `vt` lines, and
/// the `vt` that each vertex's face corners name, checked to be one per
/// vertex. Nothing here throws: texture coordinates that cannot be held per
/// vertex leave the mesh as good as it was, so they only say why not.
class VertexTextures
{
public:
  explicit VertexTextures(const std::string& name)
    : name_(name)
  {
  }

  /// A `vt` line: u [v [w]]. A bad one keeps its place (the later ones'
  /// indices) and makes the file's texture coordinates unusable.
  void addCoordinate(Tokens tokens, std::string_view line, int lineNumber)
  {
    double uvw[3] = {0.0, 0.0, 0.0};
    int count = 0;
    bool numbers = true;
    for (std::string_view token = tokens.next(); !token.empty(); token = tokens.next(), ++count)
    {
      numbers =
        numbers && count < 3 && detail::parseDouble(token, uvw[count]) && std::isfinite(uvw[count]);
    }
    if (!numbers || count == 0)
    {
      const auto first = line.find_first_not_of(" \t");
      record(lineNumber,
        "'" + std::string(line.substr(first == std::string_view::npos ? 0 : first, 60)) +
          "' is not a texture coordinate (u [v [w]], finite numbers)");
    }
    else if (coordinateCount() >= detail::maxMeshElements)
    {
      record(lineNumber, "more texture coordinates than densecorr can index");
      return;
    }
    uv_.push_back(uvw[0]);
    uv_.push_back(uvw[1]);
  }

  /// A corner of `face` at `vertex` (0-based) naming the texture coordinate
  /// `given` as the file writes it, or none; `vertexCount` vertices read so far.
  void addCorner(long long vertex, std::optional<long long> given, long long vertexCount,
    long long face, int line)
  {
    if (!given)
    {
      if (!bare_)
      {
        bare_ = TextureCorner{vertex, -1, 0, face, line};
      }
      return;
    }
    named_ = true;
    const long long count = coordinateCount();
    // 0 names none: -1, out of range however many vt follow.
    const long long texture = *given > 0 ? *given - 1 : (*given < 0 ? count + *given : -1);
    const TextureCorner corner{vertex, texture, *given, face, line};
    // A corner naming a vertex or a vt the file defines later waits for the end.
    if (vertex < vertexCount && corner.texture < count)
    {
      apply(corner);
    }
    else
    {
      deferred_.push_back(corner);
    }
  }

  /// The texture coordinates per vertex, once every line is read and the
  /// vertex references checked (`vertexCount` vertices).
  OBJTextureCoordinates finish(long long vertexCount)
  {
    OBJTextureCoordinates result;
    for (const TextureCorner& corner : deferred_)
    {
      apply(corner);
    }
    if (!named_)
    {
      return result;
    }
    if (bare_)
    {
      record(bare_->line,
        "face " + std::to_string(bare_->face) + " gives vertex " + std::to_string(bare_->vertex) +
          " no texture coordinate, where other faces give theirs");
    }
    if (!problem_.empty())
    {
      result.problem = problem_;
      return result;
    }
    result.perVertex.setZero(static_cast<Eigen::Index>(vertexCount), 2);
    for (std::size_t v = 0; v < chosen_.size(); ++v)
    {
      if (chosen_[v] >= 0)
      {
        result.perVertex.row(static_cast<Eigen::Index>(v)) << uOf(chosen_[v]), vOf(chosen_[v]);
      }
    }
    return result;
  }

private:
  long long coordinateCount() const { return static_cast<long long>(uv_.size() / 2); }
  double uOf(long long texture) const { return uv_[2 * static_cast<std::size_t>(texture)]; }
  double vOf(long long texture) const { return uv_[2 * static_cast<std::size_t>(texture) + 1]; }

  std::string describe(long long texture) const
  {
    return "vt " + std::to_string(texture + 1) + " (" + shortest(uOf(texture)) + ", " +
      shortest(vOf(texture)) + ")";
  }

  /// The first reason only: the one a user fixes first.
  void record(int line, const std::string& what)
  {
    if (problem_.empty())
    {
      problem_ = name_ + ":" + std::to_string(line) + ": " + what;
    }
  }

  void apply(const TextureCorner& corner)
  {
    const long long count = coordinateCount();
    if (corner.texture < 0 || corner.texture >= count)
    {
      const std::string range = corner.given > 0 ? " (1-based) of " + std::to_string(count)
        : corner.given < 0 ? " (relative) with only " + std::to_string(count) + " before it"
                           : ", which is none (1-based, or negative counting back)";
      record(corner.line,
        "face " + std::to_string(corner.face) + " refers to texture coordinate " +
          std::to_string(corner.given) + range);
      return;
    }
    const auto vertex = static_cast<std::size_t>(corner.vertex);
    if (vertex >= chosen_.size())
    {
      chosen_.resize(vertex + 1, -1);
      chosenLine_.resize(vertex + 1, 0);
    }
    const long long first = chosen_[vertex];
    if (first < 0)
    {
      chosen_[vertex] = corner.texture;
      chosenLine_[vertex] = corner.line;
    }
    else if (uOf(first) != uOf(corner.texture) || vOf(first) != vOf(corner.texture))
    {
      record(corner.line,
        "vertex " + std::to_string(corner.vertex) + " has two texture coordinates, " +
          describe(corner.texture) + " here and " + describe(first) + " on line " +
          std::to_string(chosenLine_[vertex]) +
          ": a texture seam, which texture coordinates held one per vertex cannot represent");
    }
  }

  const std::string& name_;
  std::vector<double> uv_;              // u, v of each vt line
  std::vector<long long> chosen_;       // each vertex's vt, -1 before a corner names one
  std::vector<int> chosenLine_;         // the line of the corner that chose it
  std::vector<TextureCorner> deferred_; // corners naming what is defined later
  std::optional<TextureCorner> bare_;   // the first corner without a vt
  bool named_ = false;                  // whether any corner names a vt
  std::string problem_;
};

/// A face corner: its vertex (0-based, resolved) and the texture reference
/// it gives, if any.
struct Corner
{
  long long vertex;
  std::optional<long long> texture;
};

class OBJParser
{
public:
  OBJParser(const std::string& data, std::string name, bool withTextures)
    : data_(data)
    , name_(std::move(name))
    , withTextures_(withTextures)
    , textures_(name_)
  {
  }

  TexturedOBJ parse()
  {
    detail::Lines lines(data_, detail::afterByteOrderMark(data_));
    std::string joined;
    for (std::string_view line; nextLine(lines, joined, line);)
    {
      readLine(line);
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
    TexturedOBJ result;
    result.mesh.points.resize(static_cast<Eigen::Index>(vertexCount), 3);
    for (std::size_t i = 0; i < points_.size(); ++i)
    {
      result.mesh.points(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
        points_[i];
    }
    result.mesh.triangles = triangles_.take();
    if (withTextures_)
    {
      result.textureCoordinates = textures_.finish(vertexCount);
    }
    return result;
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

  /// The next logical line: a line ending in a backslash continues on the
  /// next one (joined into `joined`, which `line` then views).
  bool nextLine(detail::Lines& lines, std::string& joined, std::string_view& line)
  {
    std::string_view physical;
    if (!lines.next(physical))
    {
      return false;
    }
    line_ = lines.number();
    line = physical;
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
    return true;
  }

  void readLine(std::string_view line)
  {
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
    else if (command == "vt" && withTextures_)
    {
      textures_.addCoordinate(tokens, line, line_);
    }
    // vn, vp, g, o, s, usemtl, mtllib, l, p and anything else: not geometry
    // densecorr uses (nor vt, unless texture coordinates were asked for).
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

  /// The texture reference of a corner's `t/n` or `t` (after its first
  /// slash): t and n must be integers if given.
  std::optional<long long> parseCornerRest(std::string_view corner, std::string_view rest) const
  {
    const std::size_t second = rest.find('/');
    long long texture = 0, ignored = 0;
    const std::string_view textureText = rest.substr(0, second);
    const std::string_view normal =
      second == std::string_view::npos ? std::string_view() : rest.substr(second + 1);
    const bool textureOk = textureText.empty() ? second != std::string_view::npos
                                               : detail::parseInteger(textureText, texture);
    const bool normalOk = second == std::string_view::npos ||
      (normal.find('/') == std::string_view::npos && detail::parseInteger(normal, ignored));
    if (!textureOk || !normalOk)
    {
      fail("face " + std::to_string(faces_) + ": '" + std::string(corner) +
        "' is not a corner (i, i/t, i//n or i/t/n)");
    }
    return textureText.empty() ? std::nullopt : std::optional<long long>(texture);
  }

  /// A corner `i`, `i/t`, `i//n` or `i/t/n`.
  Corner parseCorner(std::string_view corner, long long vertexCount)
  {
    const std::size_t slash = corner.find('/');
    long long index = 0;
    if (!detail::parseInteger(corner.substr(0, slash), index) || index == 0)
    {
      fail("face " + std::to_string(faces_) + ": '" + std::string(corner) +
        "' is not a vertex reference (1-based, or negative counting back)");
    }
    const std::optional<long long> texture = slash == std::string_view::npos
      ? std::nullopt
      : parseCornerRest(corner, corner.substr(slash + 1));
    if (index < 0)
    {
      // Relative: -1 is the latest vertex read.
      if (-index > vertexCount)
      {
        fail("face " + std::to_string(faces_) + " refers to vertex " + std::to_string(index) +
          " (relative) with only " + std::to_string(vertexCount) + " vertices before it");
      }
      return {vertexCount + index, texture};
    }
    if (index > vertexCount)
    {
      if (index > detail::maxMeshElements)
      {
        fail("face " + std::to_string(faces_) + " refers to vertex " + std::to_string(index) +
          " (1-based), more than densecorr can index");
      }
      forward_.push_back({faces_, line_, index});
    }
    return {index - 1, texture};
  }

  void readFace(Tokens& tokens)
  {
    const long long vertexCount = static_cast<long long>(points_.size() / 3);
    polygon_.clear();
    for (std::string_view text = tokens.next(); !text.empty(); text = tokens.next())
    {
      const Corner corner = parseCorner(text, vertexCount);
      polygon_.push_back(corner.vertex);
      if (withTextures_)
      {
        textures_.addCorner(corner.vertex, corner.texture, vertexCount, faces_, line_);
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
  bool withTextures_;
  int line_ = 0;
  long long faces_ = 0;
  std::vector<double> points_;
  std::vector<long long> polygon_;
  std::vector<ForwardReference> forward_;
  detail::TriangleList triangles_;
  VertexTextures textures_;
};
} // namespace

TriangleMesh readOBJ(std::istream& in, const std::string& name)
{
  return detail::guardMemory(
    name, [&] { return OBJParser(detail::readAll(in), name, false).parse().mesh; });
}

TriangleMesh readOBJ(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return OBJParser(detail::readFile(fileName), fileName, false).parse().mesh; });
}

TexturedOBJ readTexturedOBJ(std::istream& in, const std::string& name)
{
  return detail::guardMemory(
    name, [&] { return OBJParser(detail::readAll(in), name, true).parse(); });
}

TexturedOBJ readTexturedOBJ(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return OBJParser(detail::readFile(fileName), fileName, true).parse(); });
}

} // namespace densecorr
