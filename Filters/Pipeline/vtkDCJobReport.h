// SPDX-License-Identifier: GPL-3.0-or-later
/**
 * The report of a vtkDCDenseCorrespondence run (FORMATS.md, "report.json"),
 * read off its stages' field data: what `densecorr map` writes as
 * report.json and Python's densecorr.map() gives as a dict, less what only
 * the caller knows (the mesh and landmark files, the total time). Not
 * wrapped: vtkDCDenseCorrespondence::GetReport() gives it as JSON text.
 */
#ifndef vtkDCJobReport_h
#define vtkDCJobReport_h

#include "DenseCorrPipelineModule.h"

#include <nlohmann/json.hpp>

class vtkDCDenseCorrespondence;

namespace densecorr::vtk
{

/// The report of `job`'s last successful update: "format", "version",
/// "source" and "target" (points, triangles, filled_hole_edges),
/// "parameters", "stages", "parts", "map_refinement", "flipped_triangles"
/// and "extraction".
DENSECORRPIPELINE_EXPORT nlohmann::json jobReport(vtkDCDenseCorrespondence* job);

} // namespace densecorr::vtk

#endif
