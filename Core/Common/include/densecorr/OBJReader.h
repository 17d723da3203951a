// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_OBJReader_h
#define densecorr_OBJReader_h

#include "densecorr/Mesh.h"

#include <istream>
#include <string>

namespace densecorr
{

/// Reads the geometry of a Wavefront OBJ file: point i is the i-th `v` line
/// (x y z, an optional w and anything after it ignored), never duplicated
/// for texture coordinates or normals; each `f` line (corners `i`, `i/t`,
/// `i//n` or `i/t/n`, negative indices counting back from the latest vertex)
/// becomes a fan from its first corner, in order, as FORMATS.md requires.
/// vt, vn, g, o, s, usemtl, mtllib, l, p, other commands and comments are
/// ignored; a line ending in a backslash continues on the next. Throws
/// densecorr::Error beginning with "FILE:LINE:" on bad input.
TriangleMesh readOBJ(const std::string& fileName);
/// The same from a stream, read to its end; `name` is used in error messages.
TriangleMesh readOBJ(std::istream& in, const std::string& name);

/// An OBJ file's texture coordinates held one per vertex, as a mesh's point
/// data can hold them: only where the faces give each vertex one (u, v).
struct OBJTextureCoordinates
{
  /// #V by 2: (u, v) of each vertex (the `vt` its face corners name; v = 0
  /// where the `vt` line gives only u, w ignored); (0, 0) for a vertex no
  /// face uses. Empty when the file has none per vertex.
  Eigen::Matrix<double, Eigen::Dynamic, 2> perVertex;
  /// Why the file's texture coordinates cannot be held one per vertex,
  /// beginning with "FILE:LINE:" and naming the vertex (0-based) or the
  /// `vt`: a texture seam (a vertex whose corners name `vt`s of different
  /// values), a corner without a `vt` among corners with one, a `vt`
  /// reference out of range, or a `vt` line that is not 1 to 3 finite
  /// numbers. Empty when they can be, or when no face names a `vt`.
  std::string problem;
};

/// An OBJ file's mesh, exactly as readOBJ reads it, with its texture coordinates.
struct TexturedOBJ
{
  TriangleMesh mesh;
  OBJTextureCoordinates textureCoordinates;
};

/// readOBJ() that also reads `vt` lines and the `t` of each face corner.
/// Texture coordinates that cannot be held per vertex are no error here
/// (the mesh is as good without them): they leave perVertex empty and say
/// why in `problem`.
TexturedOBJ readTexturedOBJ(const std::string& fileName);
/// The same from a stream, read to its end; `name` is used in messages.
TexturedOBJ readTexturedOBJ(std::istream& in, const std::string& name);

} // namespace densecorr

#endif
