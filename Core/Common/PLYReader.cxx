// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/PLYReader.h"

#include "MeshFileParsing.h"

#include <cstring>
#include <sstream>
#include <vector>

namespace densecorr
{

namespace
{
using detail::Tokens;

enum class Scalar
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64
};

bool scalarFromName(std::string_view name, Scalar& type)
{
  static const struct
  {
    const char* name;
    Scalar type;
  } names[] = {{"char", Scalar::Int8}, {"int8", Scalar::Int8}, {"uchar", Scalar::UInt8},
    {"uint8", Scalar::UInt8}, {"short", Scalar::Int16}, {"int16", Scalar::Int16},
    {"ushort", Scalar::UInt16}, {"uint16", Scalar::UInt16}, {"int", Scalar::Int32},
    {"int32", Scalar::Int32}, {"uint", Scalar::UInt32}, {"uint32", Scalar::UInt32},
    {"float", Scalar::Float32}, {"float32", Scalar::Float32}, {"double", Scalar::Float64},
    {"float64", Scalar::Float64}};
  for (const auto& entry : names)
  {
    if (name == entry.name)
    {
      type = entry.type;
      return true;
    }
  }
  return false;
}

std::size_t scalarSize(Scalar type)
{
  switch (type)
  {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Float64:
      return 8;
  }
  return 8;
}

bool isFloating(Scalar type)
{
  return type == Scalar::Float32 || type == Scalar::Float64;
}

struct Property
{
  std::string name;
  bool list = false;
  Scalar countType = Scalar::UInt8;
  Scalar type = Scalar::Float32;
};

struct Element
{
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

bool hostIsLittleEndian()
{
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

struct Header
{
  Format format = Format::Ascii;
  std::vector<Element> elements;
  /// Where the data begins, and the line it begins on (for ascii).
  std::size_t dataStart = 0;
  int dataLine = 0;
};

class PLYParser
{
public:
  PLYParser(const std::string& data, std::string name)
    : data_(data)
    , name_(std::move(name))
  {
  }

  TriangleMesh parse()
  {
    const Header header = readHeader();
    findMeshProperties(header);
    checkSizes(header);
    if (header.format == Format::Ascii)
    {
      readAscii(header);
    }
    else
    {
      readBinary(header);
    }
    mesh_.triangles = triangles_.take();
    return std::move(mesh_);
  }

private:
  [[noreturn]] void fail(const std::string& what, int line = 0) const
  {
    std::ostringstream message;
    message << name_ << ":";
    if (line > 0)
    {
      message << line << ":";
    }
    message << " " << what;
    throw Error(message.str());
  }

  Header readHeader()
  {
    Header header;
    detail::Lines lines(data_, detail::afterByteOrderMark(data_));
    std::string_view line;
    if (!lines.next(line) || Tokens(line).next() != "ply")
    {
      fail("not a PLY file: it does not begin with 'ply'", 1);
    }
    bool haveFormat = false;
    while (true)
    {
      if (!lines.next(line))
      {
        fail("truncated: the PLY header has no end_header");
      }
      Tokens tokens(line);
      const std::string_view keyword = tokens.next();
      const int number = lines.number();
      if (keyword.empty() || keyword == "comment" || keyword == "obj_info")
      {
        continue;
      }
      if (keyword == "end_header")
      {
        break;
      }
      if (keyword == "format")
      {
        const std::string_view format = tokens.next();
        if (format == "ascii")
        {
          header.format = Format::Ascii;
        }
        else if (format == "binary_little_endian")
        {
          header.format = Format::BinaryLittleEndian;
        }
        else if (format == "binary_big_endian")
        {
          header.format = Format::BinaryBigEndian;
        }
        else
        {
          fail("unknown PLY format '" + std::string(format) + "'", number);
        }
        haveFormat = true;
      }
      else if (keyword == "element")
      {
        Element element;
        element.name = std::string(tokens.next());
        if (element.name.empty() || !detail::parseInteger(tokens.next(), element.count) ||
          element.count < 0)
        {
          fail("expected 'element NAME COUNT' with a non-negative count", number);
        }
        header.elements.push_back(std::move(element));
      }
      else if (keyword == "property")
      {
        if (header.elements.empty())
        {
          fail("a property before any element", number);
        }
        Property property;
        std::string_view type = tokens.next();
        if (type == "list")
        {
          property.list = true;
          if (!scalarFromName(tokens.next(), property.countType))
          {
            fail("unknown list count type in '" + std::string(line) + "'", number);
          }
          type = tokens.next();
        }
        if (!scalarFromName(type, property.type))
        {
          fail("unknown property type in '" + std::string(line) + "'", number);
        }
        property.name = std::string(tokens.next());
        if (property.name.empty())
        {
          fail("a property without a name", number);
        }
        header.elements.back().properties.push_back(std::move(property));
      }
      else
      {
        fail("unknown PLY header line '" + std::string(line) + "'", number);
      }
    }
    if (!haveFormat)
    {
      fail("the PLY header has no format line");
    }
    header.dataStart = lines.position();
    header.dataLine = lines.number();
    return header;
  }

  /// Finds the element vertex with x, y, z and the face element's corner list.
  void findMeshProperties(const Header& header)
  {
    for (std::size_t e = 0; e < header.elements.size(); ++e)
    {
      const Element& element = header.elements[e];
      if (element.name == "vertex" && vertexElement_ < 0)
      {
        vertexElement_ = static_cast<int>(e);
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const Property& property = element.properties[p];
          for (int c = 0; c < 3; ++c)
          {
            if (property.name == std::string(1, static_cast<char>('x' + c)) && coordinate_[c] < 0)
            {
              if (property.list)
              {
                fail(std::string("vertex property ") + property.name + " is a list");
              }
              coordinate_[c] = static_cast<int>(p);
            }
          }
        }
        if (coordinate_[0] < 0 || coordinate_[1] < 0 || coordinate_[2] < 0)
        {
          fail("element vertex lacks one of the properties x, y, z");
        }
        vertexCount_ = element.count;
      }
      else if (element.name == "face" && faceElement_ < 0)
      {
        faceElement_ = static_cast<int>(e);
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const Property& property = element.properties[p];
          if ((property.name == "vertex_indices" || property.name == "vertex_index") &&
            cornerList_ < 0)
          {
            if (!property.list)
            {
              fail("face property " + property.name + " is not a list");
            }
            cornerList_ = static_cast<int>(p);
          }
        }
        if (cornerList_ < 0 && element.count > 0)
        {
          fail("element face has no list property vertex_indices (or vertex_index)");
        }
      }
    }
    if (vertexElement_ < 0)
    {
      fail("the PLY file has no element vertex");
    }
    if (vertexCount_ > detail::maxMeshElements)
    {
      fail("more vertices (" + std::to_string(vertexCount_) + ") than densecorr can index");
    }
  }

  long long elementCount(int e, const Header& header) const
  {
    return e < 0 ? 0 : header.elements[static_cast<std::size_t>(e)].count;
  }

  /// Rejects counts the file cannot hold before anything is allocated: a
  /// binary item takes at least its scalars' and list counts' bytes, an ascii
  /// value at least 2 bytes (a digit and a separator).
  void checkSizes(const Header& header) const
  {
    const unsigned long long available = data_.size() - header.dataStart;
    const bool ascii = header.format == Format::Ascii;
    unsigned long long needed = 0;
    for (const Element& element : header.elements)
    {
      unsigned long long itemBytes = 0;
      for (const Property& property : element.properties)
      {
        itemBytes += ascii ? 2 : scalarSize(property.list ? property.countType : property.type);
      }
      if (itemBytes == 0 || element.count == 0)
      {
        continue;
      }
      const auto count = static_cast<unsigned long long>(element.count);
      if (count > available / itemBytes || needed + count * itemBytes > available)
      {
        fail("truncated or damaged: the header promises " + std::to_string(vertexCountOf(header)) +
          " vertices and " + std::to_string(elementCount(faceElement_, header)) +
          " faces, more than the " + std::to_string(available) +
          " bytes after the header can hold (element " + element.name + ": " +
          std::to_string(element.count) + " items of at least " + std::to_string(itemBytes) +
          " bytes)");
      }
      needed += count * itemBytes;
    }
  }

  long long vertexCountOf(const Header& header) const
  {
    return elementCount(vertexElement_, header);
  }

  std::string elementWord(const Element& element) const
  {
    if (element.name == "vertex")
    {
      return "vertices";
    }
    if (element.name == "face")
    {
      return "faces";
    }
    return "'" + element.name + "' elements";
  }

  void addCoordinate(long long vertex, int c, double value, int line)
  {
    if (!std::isfinite(value))
    {
      fail(detail::nonFiniteMessage(vertex, value), line);
    }
    mesh_.points(vertex, c) = value;
  }

  void addFace(long long face, int line)
  {
    if (polygon_.size() < 3)
    {
      fail("face " + std::to_string(face) + " has " + std::to_string(polygon_.size()) +
          " corners, at least 3 are needed",
        line);
    }
    for (long long index : polygon_)
    {
      if (index < 0 || index >= vertexCount_)
      {
        fail("face " + std::to_string(face) + " refers to vertex " + std::to_string(index) +
            " of " + std::to_string(vertexCount_),
          line);
      }
    }
    triangles_.addFan(polygon_, polygon_.size());
    if (static_cast<long long>(triangles_.size()) > detail::maxMeshElements)
    {
      fail("more triangles than densecorr can index", line);
    }
  }

  // ---- ascii ----

  void readAscii(const Header& header)
  {
    detail::Lines lines(data_, header.dataStart);
    // Lines keeps its own count from the data's start: offset it to the file's.
    const int lineOffset = header.dataLine;
    mesh_.points.resize(vertexCount_, 3);
    for (std::size_t e = 0; e < header.elements.size(); ++e)
    {
      const Element& element = header.elements[e];
      const bool vertices = static_cast<int>(e) == vertexElement_;
      const bool faces = static_cast<int>(e) == faceElement_;
      if (element.properties.empty())
      {
        continue;
      }
      for (long long item = 0; item < element.count; ++item)
      {
        std::string_view line;
        bool found = false;
        while (lines.next(line))
        {
          if (!Tokens(line).atEnd())
          {
            found = true;
            break;
          }
        }
        if (!found)
        {
          fail("truncated: expected " + std::to_string(element.count) + " " + elementWord(element) +
            ", the file ends after " + std::to_string(item));
        }
        const int number = lineOffset + lines.number();
        Tokens tokens(line);
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const Property& property = element.properties[p];
          if (property.list)
          {
            const long long count = asciiInteger(tokens, element, item, number);
            if (count < 0 || static_cast<unsigned long long>(count) > tokens.remaining())
            {
              fail(element.name + " " + std::to_string(item) + ": its list " + property.name +
                  " claims " + std::to_string(count) + " values, the line has " +
                  std::to_string(tokens.remaining()),
                number);
            }
            const bool corners = faces && static_cast<int>(p) == cornerList_;
            if (corners)
            {
              polygon_.resize(static_cast<std::size_t>(count));
            }
            for (long long k = 0; k < count; ++k)
            {
              const double value = asciiValue(tokens, property.type, element, item, number);
              if (corners)
              {
                polygon_[static_cast<std::size_t>(k)] = integral(value, item, number);
              }
            }
          }
          else
          {
            const double value = asciiValue(tokens, property.type, element, item, number);
            if (vertices)
            {
              for (int c = 0; c < 3; ++c)
              {
                if (static_cast<int>(p) == coordinate_[c])
                {
                  addCoordinate(item, c, value, number);
                }
              }
            }
          }
        }
        if (!tokens.atEnd())
        {
          fail(element.name + " " + std::to_string(item) + " has more values than the header " +
              "declares",
            number);
        }
        if (faces)
        {
          addFace(item, number);
        }
      }
    }
    std::string_view line;
    while (lines.next(line))
    {
      if (!Tokens(line).atEnd())
      {
        fail(
          "trailing data after the last element the header declares", lineOffset + lines.number());
      }
    }
  }

  long long integral(double value, long long face, int line) const
  {
    if (!(value >= -9.2e18 && value <= 9.2e18) ||
      value != static_cast<double>(static_cast<long long>(value)))
    {
      fail("face " + std::to_string(face) + " has a corner that is not a vertex index", line);
    }
    return static_cast<long long>(value);
  }

  long long asciiInteger(Tokens& tokens, const Element& element, long long item, int line) const
  {
    const std::string_view token = tokens.next();
    long long value = 0;
    if (!detail::parseInteger(token, value))
    {
      fail(element.name + " " + std::to_string(item) + ": expected a list count, found '" +
          std::string(token) + "'",
        line);
    }
    return value;
  }

  double asciiValue(
    Tokens& tokens, Scalar type, const Element& element, long long item, int line) const
  {
    const std::string_view token = tokens.next();
    if (token.empty())
    {
      fail(element.name + " " + std::to_string(item) + " has fewer values than the header " +
          "declares",
        line);
    }
    if (!isFloating(type))
    {
      long long value = 0;
      if (detail::parseInteger(token, value))
      {
        return static_cast<double>(value);
      }
    }
    double value = 0.0;
    if (!detail::parseDouble(token, value))
    {
      fail(element.name + " " + std::to_string(item) + ": '" + std::string(token) +
          "' is not a number",
        line);
    }
    return value;
  }

  // ---- binary ----

  void readBinary(const Header& header)
  {
    swap_ = (header.format == Format::BinaryLittleEndian) != hostIsLittleEndian();
    position_ = header.dataStart;
    mesh_.points.resize(vertexCount_, 3);
    for (std::size_t e = 0; e < header.elements.size(); ++e)
    {
      const Element& element = header.elements[e];
      const bool vertices = static_cast<int>(e) == vertexElement_;
      const bool faces = static_cast<int>(e) == faceElement_;
      if (element.properties.empty())
      {
        continue;
      }
      for (long long item = 0; item < element.count; ++item)
      {
        for (std::size_t p = 0; p < element.properties.size(); ++p)
        {
          const Property& property = element.properties[p];
          if (property.list)
          {
            const double countValue = binaryValue(property.countType, element, item);
            const std::size_t itemSize = scalarSize(property.type);
            const std::size_t left = data_.size() - position_;
            if (countValue < 0 || countValue > static_cast<double>(left / itemSize))
            {
              if (countValue < 0 || !faces || static_cast<int>(p) != cornerList_)
              {
                fail(element.name + " " + std::to_string(item) + ": its list " + property.name +
                  " claims " + std::to_string(static_cast<long long>(countValue)) +
                  " values, the file has bytes for " + std::to_string(left / itemSize));
              }
              fail("truncated: face " + std::to_string(item) + " claims " +
                std::to_string(static_cast<long long>(countValue)) + " corners, the file ends " +
                "after " + std::to_string(left / itemSize) + " more indices");
            }
            const auto count = static_cast<std::size_t>(countValue);
            if (faces && static_cast<int>(p) == cornerList_)
            {
              polygon_.resize(count);
              for (std::size_t k = 0; k < count; ++k)
              {
                polygon_[k] = integral(binaryValue(property.type, element, item), item, 0);
              }
            }
            else
            {
              position_ += count * itemSize;
            }
          }
          else
          {
            const double value = binaryValue(property.type, element, item);
            if (vertices)
            {
              for (int c = 0; c < 3; ++c)
              {
                if (static_cast<int>(p) == coordinate_[c])
                {
                  addCoordinate(item, c, value, 0);
                }
              }
            }
          }
        }
        if (faces)
        {
          addFace(item, 0);
        }
      }
    }
    for (std::size_t i = position_; i < data_.size(); ++i)
    {
      if (!detail::isSpace(data_[i]))
      {
        fail("trailing bytes: the elements the header declares end at byte " +
          std::to_string(position_) + ", the file has " + std::to_string(data_.size()));
      }
    }
  }

  /// The next binary scalar; "truncated" naming the element when the data ends.
  double binaryValue(Scalar type, const Element& element, long long item)
  {
    const std::size_t size = scalarSize(type);
    if (data_.size() - position_ < size)
    {
      fail("truncated: expected " + std::to_string(element.count) + " " + elementWord(element) +
        ", the file ends after " + std::to_string(item));
    }
    unsigned char bytes[8];
    std::memcpy(bytes, data_.data() + position_, size);
    position_ += size;
    if (swap_)
    {
      for (std::size_t i = 0; i < size / 2; ++i)
      {
        std::swap(bytes[i], bytes[size - 1 - i]);
      }
    }
    switch (type)
    {
      case Scalar::Int8:
        return static_cast<double>(static_cast<signed char>(bytes[0]));
      case Scalar::UInt8:
        return static_cast<double>(bytes[0]);
      case Scalar::Int16:
        return load<std::int16_t>(bytes);
      case Scalar::UInt16:
        return load<std::uint16_t>(bytes);
      case Scalar::Int32:
        return load<std::int32_t>(bytes);
      case Scalar::UInt32:
        return load<std::uint32_t>(bytes);
      case Scalar::Float32:
        return load<float>(bytes);
      case Scalar::Float64:
        return load<double>(bytes);
    }
    return 0.0;
  }

  template <typename T>
  static double load(const unsigned char* bytes)
  {
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return static_cast<double>(value);
  }

  const std::string& data_;
  std::string name_;
  int vertexElement_ = -1;
  int faceElement_ = -1;
  int coordinate_[3] = {-1, -1, -1};
  int cornerList_ = -1;
  long long vertexCount_ = 0;
  TriangleMesh mesh_;
  detail::TriangleList triangles_;
  std::vector<long long> polygon_;
  bool swap_ = false;
  std::size_t position_ = 0;
};
} // namespace

TriangleMesh readPLY(std::istream& in, const std::string& name)
{
  return detail::guardMemory(name, [&] { return PLYParser(detail::readAll(in), name).parse(); });
}

TriangleMesh readPLY(const std::string& fileName)
{
  return detail::guardMemory(
    fileName, [&] { return PLYParser(detail::readFile(fileName), fileName).parse(); });
}

} // namespace densecorr
