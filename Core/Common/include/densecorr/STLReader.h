// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_STLReader_h
#define densecorr_STLReader_h

#include "densecorr/Mesh.h"

#include <istream>
#include <string>

namespace densecorr
{

/// Reads an STL file, binary or ascii. A file is binary when its size is
/// exactly 84 + 50 n bytes for the n its header states (a binary header may
/// begin with "solid" too); otherwise a file beginning with "solid" is ascii,
/// and anything else is a binary file of the wrong size ("truncated" or
/// "trailing bytes", naming the counts). STL is a triangle soup: exactly
/// equal corners are merged into one point, points numbered in order of first
/// appearance, and triangles whose merged corners coincide are dropped, as
/// vtkSTLReader does with its default merging. Ascii coordinates are kept in
/// double precision. Throws densecorr::Error beginning with the file name.
TriangleMesh readSTL(const std::string& fileName);
/// The same from a stream, read to its end; `name` is used in error messages.
TriangleMesh readSTL(std::istream& in, const std::string& name);

} // namespace densecorr

#endif
