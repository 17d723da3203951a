// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core/Common: what reading, writing and resolving landmark files
// share, so that their messages and the header they check are one.
#ifndef densecorr_LandmarkFormat_h
#define densecorr_LandmarkFormat_h

#include "densecorr/Mesh.h"

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace densecorr::detail
{

inline constexpr const char* formatName = "densecorr-landmarks";
inline constexpr int formatVersion = 1;

inline std::string inQuotes(const std::string& text)
{
  return '"' + text + '"';
}

/// A number in a message: 12 digits, enough to tell coordinates apart.
inline std::string numberText(double value)
{
  std::ostringstream text;
  text << std::setprecision(12) << value;
  return text.str();
}

/// Throws the error "fileName: where: what" (no "where: " when empty).
[[noreturn]] inline void fail(
  const std::string& fileName, const std::string& where, const std::string& what)
{
  throw Error(fileName + ": " + (where.empty() ? "" : where + ": ") + what);
}

} // namespace densecorr::detail

#endif
