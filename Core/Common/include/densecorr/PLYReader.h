// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_PLYReader_h
#define densecorr_PLYReader_h

#include "densecorr/Mesh.h"

#include <istream>
#include <string>

namespace densecorr
{

/// Reads a PLY file: ascii, binary_little_endian or binary_big_endian.
/// Points are the x, y, z properties of element `vertex`, of any PLY scalar
/// type, kept in double precision; triangles come from the list property
/// `vertex_indices` (or `vertex_index`) of element `face`, polygons becoming
/// fans from their first corner, in order, as FORMATS.md requires. Other
/// properties and elements are skipped; comments and obj_info are ignored.
/// Every count and index is checked (counts against the size of the file
/// before anything is allocated from them); a problem throws densecorr::Error
/// whose message begins with the file name (and the line, for ascii data).
TriangleMesh readPLY(const std::string& fileName);
/// The same from a stream, read to its end; `name` is used in error messages.
TriangleMesh readPLY(std::istream& in, const std::string& name);

} // namespace densecorr

#endif
