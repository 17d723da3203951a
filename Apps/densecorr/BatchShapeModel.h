// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr batch --shape-model: the statistical shape model of the mapped
// targets (FORMATS.md, "Batch").
#ifndef densecorr_app_BatchShapeModel_h
#define densecorr_app_BatchShapeModel_h

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

class vtkPolyData;

namespace densecorr::app
{

/// Each mapped target as the template's mesh at the target's shape (the
/// images of the template's points, `DIR/<id>/source_to_target.vtp`), aligned
/// by generalised Procrustes, rigidly and with scale, and the mean shape, the
/// PCA modes and the per-target scores of each, written into
/// `DIR/shape_model/` (whole or not at all); with `pictures`, the mean and
/// the first three modes at -2 and +2 standard deviations as a PNG. Returns
/// what batch_summary.json says of it. Throws densecorr::Error when fewer
/// than two targets are mapped.
nlohmann::json writeShapeModel(const std::filesystem::path& directory,
  const std::vector<std::string>& mappedIds, vtkPolyData* templateMesh, bool pictures);

} // namespace densecorr::app

#endif
