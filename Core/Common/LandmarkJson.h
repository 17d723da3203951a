// SPDX-License-Identifier: GPL-3.0-or-later
// Private to Core/Common: how the landmark readers take in their files, so
// that densecorr's landmark files and the per-mesh ones (MarkupsLandmarks.h)
// are read, and their JSON checked, the same way.
#ifndef densecorr_LandmarkJson_h
#define densecorr_LandmarkJson_h

#include <nlohmann/json.hpp>

#include <string>

namespace densecorr::detail
{

/// The whole of file `fileName`. Throws densecorr::Error naming it when it is
/// a directory or cannot be opened.
std::string readLandmarkText(const std::string& fileName);

/// `text` as JSON. Throws densecorr::Error, starting with fileName, on a
/// syntax error (with its line and column), on a key repeated within one
/// object (nlohmann::json would keep only the last value and hide the
/// mistake) and on nesting far deeper than any landmark file needs.
nlohmann::json parseJson(const std::string& text, const std::string& fileName);

/// A JSON value as it appears in the file, shortened for a message.
std::string shortText(const nlohmann::json& value);

} // namespace densecorr::detail

#endif
