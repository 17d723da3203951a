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

} // namespace densecorr

#endif
