// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmark suite's cases on disk, shared by `densecorr suite` and
// `densecorr benchmark`.
#ifndef densecorr_app_Suite_h
#define densecorr_app_Suite_h

#include "densecorr/SuiteGenerator.h"

#include <filesystem>

namespace densecorr::app
{

class CommandLine;

/// The files of one case, as writeSuiteCase() names them.
struct SuiteCaseFiles
{
  std::filesystem::path source;
  std::filesystem::path target;
  std::filesystem::path landmarks;
  std::filesystem::path groundTruth;
};

/// Writes case c into directory (created): source.vtp, target.vtp,
/// landmarks.json, ground_truth.csv and exact/ (the exact mapping, in the
/// format of 'densecorr map --output').
SuiteCaseFiles writeSuiteCase(const SuiteCase& c, const std::filesystem::path& directory);

/// The size that --size names (small, the default, or full).
SuiteSize suiteSize(const CommandLine& line);

} // namespace densecorr::app

#endif
