// SPDX-License-Identifier: GPL-3.0-or-later
// The pictures of `densecorr map --pictures`: the parts with landmarks and
// paths, a checkerboard and colours carried through the map, and the aligned
// flattenings overlaid. Rendered offscreen with VTK (needs an X display).
#ifndef densecorr_app_MapPictures_h
#define densecorr_app_MapPictures_h

#include <nlohmann/json.hpp>

#include <filesystem>

class vtkDCDenseCorrespondence;

namespace densecorr::app
{

/// Writes the PNGs into `directory`; returns their file names.
nlohmann::json drawPictures(vtkDCDenseCorrespondence* job, const std::filesystem::path& directory);

} // namespace densecorr::app

#endif
