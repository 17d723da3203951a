// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef densecorr_OFFReader_h
#define densecorr_OFFReader_h

#include "densecorr/Mesh.h"

#include <istream>
#include <string>

namespace densecorr
{

/// Reads an OFF file (plain OFF, with optional colours after each face).
/// Polygons become fans from their first corner, in order, as FORMATS.md
/// requires. Throws densecorr::Error naming the file and line on bad input.
TriangleMesh readOFF(const std::string& fileName);
/// The same from a stream; `name` is used in error messages.
TriangleMesh readOFF(std::istream& in, const std::string& name);

} // namespace densecorr

#endif
