// SPDX-License-Identifier: GPL-3.0-or-later
// What densecorr map and densecorr batch share: one pair's job, its files
// (FORMATS.md, "Dense correspondence output") and its report.
#ifndef densecorr_app_MapJob_h
#define densecorr_app_MapJob_h

#include "Output.h"
#include "StageOptions.h"

#include "vtkDCDenseCorrespondence.h"

#include <nlohmann/json.hpp>

#include <string>

namespace densecorr::app
{

/// The command line's stage options, set on the job.
void applyOptions(vtkDCDenseCorrespondence* job, const CutOptions& cut,
  const FlattenOptions& flatten, const AlignOptions& align);

/// Updates the job, its progress shown as `what`; its error is a
/// densecorr::Error.
void runJob(vtkDCDenseCorrespondence* job, const std::string& what);

/// Writes source_to_target.vtp and target_to_source.vtp into `output`.
void writeMaps(vtkDCDenseCorrespondence* job, const StagedOutput& output);

/// report.json: the job's report with the files it mapped, how the landmarks
/// were given, and the total time.
nlohmann::json mapReport(vtkDCDenseCorrespondence* job, const std::string& sourceFile,
  const std::string& targetFile, const nlohmann::json& landmarks, double seconds);

/// The stage times, the parts and the folds, as densecorr map prints them.
void printSummary(vtkDCDenseCorrespondence* job, const nlohmann::json& summary);

} // namespace densecorr::app

#endif
