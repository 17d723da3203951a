// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr batch's manifest (FORMATS.md, "Batch"): a CSV with the header
// mesh,landmarks,id and a row per target.
#ifndef densecorr_app_BatchManifest_h
#define densecorr_app_BatchManifest_h

#include <string>
#include <vector>

namespace densecorr::app
{

struct BatchTarget
{
  /// The target's name, and its output directory's: the `id` column, or
  /// the mesh file's stem.
  std::string id;
  /// The mesh and its landmark file, relative paths taken from the
  /// manifest's directory.
  std::string mesh;
  std::string landmarks;
  /// Where the manifest gives it, for messages: "MANIFEST.csv:4".
  std::string where;
};

/// The targets of a manifest, in its order. Throws densecorr::Error naming
/// the file and the line: no header with `mesh` and `landmarks`, a row with
/// another number of fields, an empty mesh or landmarks, an id that cannot
/// be a directory name or is given twice, no row at all.
std::vector<BatchTarget> readBatchManifest(const std::string& fileName);

} // namespace densecorr::app

#endif
