// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr map: the whole job, with its report (and pictures on request).
#include "CommandLine.h"
#include "Commands.h"
#include "LandmarkInputs.h"
#include "MapJob.h"
#include "MapPictures.h"
#include "Output.h"
#include "StageOptions.h"

#include "vtkDCDenseCorrespondence.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/Parallel.h"

#include <nlohmann/json.hpp>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <chrono>
#include <memory>
#include <utility>

namespace densecorr::app
{

const char* const mapUsage =
  "usage: densecorr map SOURCE TARGET --landmarks L.json --output DIR\n"
  "       densecorr map SOURCE TARGET --source-landmarks A --target-landmarks B --output DIR\n"
  "                     [--pictures] [cut, flatten, align and correspondence options]\n"
  "\n"
  "Computes the dense correspondence of SOURCE and TARGET from the landmarks and\n"
  "closed paths of L.json: cut, flatten, align boundaries, deform by cage, extract.\n"
  "Instead of L.json, A and B may give each mesh's landmarks, matched by label: 3D\n"
  "Slicer markups (.mrk.json: point lists, and closed curves as closed paths), 3D\n"
  "Slicer's .fcsv, or CSV with a header name,x,y,z (FORMATS.md).\n"
  "Writes DIR/source_to_target.vtp, DIR/target_to_source.vtp and DIR/report.json\n"
  "(FORMATS.md); --pictures adds PNGs (needs a display: run under xvfb-run -a on a\n"
  "headless machine). DIR appears only when the whole job succeeds.\n"
  "The options set the stages' parameters, with the stage filters' defaults\n"
  "(vtkDCDenseCorrespondence's properties of the same names):\n"
  "\n" DENSECORR_CUT_OPTIONS_HELP DENSECORR_SLIT_OPTIONS_HELP DENSECORR_FLATTEN_OPTIONS_HELP
    DENSECORR_ALIGN_OPTIONS_HELP;

namespace
{
using json = nlohmann::json;

/// SOURCE, TARGET and the landmark files must not be --output.
void requireDistinctPaths(const CommandLine& line, const LandmarkInputs& landmarks)
{
  std::vector<std::pair<std::string, std::string>> inputs = {
    {"SOURCE", line.positional()[0]}, {"TARGET", line.positional()[1]}};
  const auto files = landmarks.files();
  inputs.insert(inputs.end(), files.begin(), files.end());
  requireDistinctFiles(inputs, {{"--output", line.required("output")}});
}
} // namespace

int runMap(const std::vector<std::string>& args)
{
  const CommandLine line(args,
    join({{"output"}, LandmarkInputs::options, CutOptions::options, FlattenOptions::options,
      AlignOptions::options}),
    join({{"pictures"}, CutOptions::flags, CutOptions::jobFlags, AlignOptions::flags}));
  // Every option is checked before any work.
  const CutOptions cut(line);
  const FlattenOptions flatten(line);
  const AlignOptions align(line);
  if (line.positional().size() != 2)
  {
    throw UsageError{"expected two meshes: SOURCE and TARGET"};
  }
  const LandmarkInputs landmarks(line, LandmarkInputs::Forms::EitherForm);
  requireDistinctPaths(line, landmarks);
  // Files per mesh are read and paired before any work too.
  const auto paired =
    landmarks.perMesh() ? std::make_shared<const LandmarkFile>(landmarks.readPair()) : nullptr;
  StagedOutput output(line.required("output"), StagedOutput::Kind::Directory);
  const auto start = std::chrono::steady_clock::now();
  // The two meshes are read, and the two maps written, side by side: each
  // takes a quarter of a second at 100k vertices.
  std::array<vtkSmartPointer<vtkPolyData>, 2> meshes;
  densecorr::parallelFor(
    2, [&](int side) { meshes[side] = densecorr::vtk::readMesh(line.positional()[side]); });
  vtkNew<vtkDCDenseCorrespondence> job;
  job->SetSourceData(meshes[0]);
  job->SetTargetData(meshes[1]);
  job->SetLandmarkFileName(landmarks.landmarkFile().c_str());
  job->SetLandmarks(paired);
  applyOptions(job, cut, flatten, align);
  runJob(job, "mapping");
  writeMaps(job, output);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json summary =
    mapReport(job, line.positional()[0], line.positional()[1], landmarks.reportValue(), seconds);
  if (line.has("pictures"))
  {
    summary["pictures"] = drawPictures(job, output.staging());
  }
  output.writeText("report.json", summary.dump(2) + "\n");
  output.commit();
  printSummary(job, summary);
  return 0;
}

} // namespace densecorr::app
