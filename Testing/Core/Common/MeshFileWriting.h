// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of the mesh formats the Core readers read, for the readers' round
// trips: written here independently of the readers, in every variant.
#ifndef MeshFileWriting_h
#define MeshFileWriting_h

#include "densecorr/Mesh.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace densecorr::testing
{

/// A number that reads back to the same double.
inline std::string exact(double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

/// Appends the bytes of `value`, little- or big-endian.
template <typename T>
void appendBinary(std::string& out, T value, bool bigEndian)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  const bool hostLittle = first == 1;
  if (hostLittle == bigEndian)
  {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
    {
      std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
  }
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

enum class PLYFormat
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian
};

/// A PLY file of `mesh` with double coordinates, an extra vertex property
/// (uchar red) between them, an extra face property after the corners, an
/// extra list and an extra element, all of which the reader must skip.
inline std::string writePLY(const TriangleMesh& mesh, PLYFormat format)
{
  std::string out = "ply\n";
  out += format == PLYFormat::Ascii
    ? "format ascii 1.0\n"
    : (format == PLYFormat::BinaryLittleEndian ? "format binary_little_endian 1.0\n"
                                               : "format binary_big_endian 1.0\n");
  out += "comment written by the densecorr tests\nobj_info nothing\n";
  out += "element vertex " + std::to_string(mesh.vertexCount()) + "\n";
  out += "property double x\nproperty uchar red\nproperty float64 y\nproperty double z\n";
  out += "element face " + std::to_string(mesh.triangleCount()) + "\n";
  out += "property list uchar int vertex_indices\nproperty int flags\n";
  out += "property list uint16 float texcoord\n";
  out += "element edge 2\nproperty int vertex1\nproperty list uchar int32 more\n";
  out += "end_header\n";
  const bool big = format == PLYFormat::BinaryBigEndian;
  for (int i = 0; i < mesh.vertexCount(); ++i)
  {
    if (format == PLYFormat::Ascii)
    {
      out += exact(mesh.points(i, 0)) + " 7 " + exact(mesh.points(i, 1)) + " " +
        exact(mesh.points(i, 2)) + "\n";
    }
    else
    {
      appendBinary<double>(out, mesh.points(i, 0), big);
      appendBinary<std::uint8_t>(out, 7, big);
      appendBinary<double>(out, mesh.points(i, 1), big);
      appendBinary<double>(out, mesh.points(i, 2), big);
    }
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    if (format == PLYFormat::Ascii)
    {
      out += "3 " + std::to_string(mesh.triangles(f, 0)) + " " +
        std::to_string(mesh.triangles(f, 1)) + " " + std::to_string(mesh.triangles(f, 2)) +
        " -1 2 0.5 0.25\n";
    }
    else
    {
      appendBinary<std::uint8_t>(out, 3, big);
      for (int c = 0; c < 3; ++c)
      {
        appendBinary<std::int32_t>(out, mesh.triangles(f, c), big);
      }
      appendBinary<std::int32_t>(out, -1, big);
      appendBinary<std::uint16_t>(out, 2, big);
      appendBinary<float>(out, 0.5f, big);
      appendBinary<float>(out, 0.25f, big);
    }
  }
  for (int e = 0; e < 2; ++e)
  {
    if (format == PLYFormat::Ascii)
    {
      out += "1 2 5 6\n";
    }
    else
    {
      appendBinary<std::int32_t>(out, 1, big);
      appendBinary<std::uint8_t>(out, 2, big);
      appendBinary<std::int32_t>(out, 5, big);
      appendBinary<std::int32_t>(out, 6, big);
    }
  }
  return out;
}

/// A binary STL of `mesh` (float coordinates), with `header` as its 80 bytes.
inline std::string writeBinarySTL(const TriangleMesh& mesh, const std::string& header = "")
{
  std::string out = header.substr(0, 80);
  out.resize(80, ' ');
  appendBinary<std::uint32_t>(out, static_cast<std::uint32_t>(mesh.triangleCount()), false);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      appendBinary<float>(out, 0.0f, false);
    }
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        appendBinary<float>(out, static_cast<float>(mesh.points(mesh.triangles(f, k), c)), false);
      }
    }
    appendBinary<std::uint16_t>(out, 0, false);
  }
  return out;
}

inline std::string writeAsciiSTL(const TriangleMesh& mesh)
{
  std::string out = "solid test\n";
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    out += "  facet normal 0 0 1\n    outer loop\n";
    for (int k = 0; k < 3; ++k)
    {
      const int p = mesh.triangles(f, k);
      out += "      vertex " + exact(mesh.points(p, 0)) + " " + exact(mesh.points(p, 1)) + " " +
        exact(mesh.points(p, 2)) + "\n";
    }
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid test\n";
  return out;
}

/// An OBJ of `mesh`; with `decorated`, texture coordinates and normals whose
/// indices differ from the vertices', and relative indices on odd faces.
inline std::string writeOBJ(const TriangleMesh& mesh, bool decorated)
{
  std::string out = "# densecorr test\nmtllib none.mtl\no mesh\n";
  for (int i = 0; i < mesh.vertexCount(); ++i)
  {
    out += "v " + exact(mesh.points(i, 0)) + " " + exact(mesh.points(i, 1)) + " " +
      exact(mesh.points(i, 2)) + "\n";
  }
  if (decorated)
  {
    out += "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\ns off\nusemtl skin\ng part\n";
  }
  const int n = mesh.vertexCount();
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    out += "f";
    for (int k = 0; k < 3; ++k)
    {
      const int p = mesh.triangles(f, k);
      const std::string index =
        decorated && f % 2 == 1 ? std::to_string(p - n) : std::to_string(p + 1);
      if (!decorated)
      {
        out += " " + index;
      }
      else if (f % 3 == 0)
      {
        out += " " + index + "/" + std::to_string(k + 1) + "/1";
      }
      else if (f % 3 == 1)
      {
        out += " " + index + "//1";
      }
      else
      {
        out += " " + index + "/" + std::to_string(k + 1);
      }
    }
    out += "\n";
  }
  return out;
}

inline std::string writeOFF(const TriangleMesh& mesh)
{
  std::string out = "OFF\n" + std::to_string(mesh.vertexCount()) + " " +
    std::to_string(mesh.triangleCount()) + " 0\n";
  for (int i = 0; i < mesh.vertexCount(); ++i)
  {
    out += exact(mesh.points(i, 0)) + " " + exact(mesh.points(i, 1)) + " " +
      exact(mesh.points(i, 2)) + "\n";
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    out += "3 " + std::to_string(mesh.triangles(f, 0)) + " " +
      std::to_string(mesh.triangles(f, 1)) + " " + std::to_string(mesh.triangles(f, 2)) + "\n";
  }
  return out;
}

/// `mesh` with coordinates that need all of a double's 53 bits.
inline TriangleMesh withFullPrecision(TriangleMesh mesh)
{
  for (int i = 0; i < mesh.vertexCount(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      mesh.points(i, c) += 1e-9 * std::sin(1.0 + i + 0.3 * c);
    }
  }
  return mesh;
}

/// `mesh` as an STL soup reads it: points renumbered in order of first
/// appearance in the triangles (all points of `mesh` are distinct), unused
/// points left out.
inline TriangleMesh asFirstAppearance(const TriangleMesh& mesh)
{
  std::map<int, int> renumber;
  TriangleMesh result;
  result.triangles.resize(mesh.triangleCount(), 3);
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto inserted =
        renumber.emplace(mesh.triangles(f, k), static_cast<int>(renumber.size()));
      result.triangles(f, k) = inserted.first->second;
    }
  }
  result.points.resize(static_cast<Eigen::Index>(renumber.size()), 3);
  for (const auto& [old, now] : renumber)
  {
    result.points.row(now) = mesh.points.row(old);
  }
  return result;
}

/// Writes `text` to `fileName` byte for byte.
inline void writeFile(const std::string& fileName, const std::string& text)
{
  std::ofstream(fileName, std::ios::binary) << text;
}

/// The message of the densecorr::Error that `read(stream)` throws on a
/// stream of `text`; empty when it reads without one.
template <typename Read>
std::string readError(const std::string& text, Read&& read)
{
  std::istringstream in(text);
  try
  {
    read(in);
  }
  catch (const densecorr::Error& error)
  {
    return error.what();
  }
  return "";
}

} // namespace densecorr::testing

#endif
