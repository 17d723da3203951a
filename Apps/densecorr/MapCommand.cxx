// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr map: the whole job, with its report (and pictures on request).
#include "CommandLine.h"
#include "Commands.h"
#include "LandmarkInputs.h"
#include "MapPictures.h"
#include "Output.h"
#include "Progress.h"
#include "StageOptions.h"

#include "vtkDCDenseCorrespondence.h"
#include "vtkDCJobReport.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/Parallel.h"

#include <nlohmann/json.hpp>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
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
  "\n" DENSECORR_CUT_OPTIONS_HELP DENSECORR_FLATTEN_OPTIONS_HELP DENSECORR_ALIGN_OPTIONS_HELP;

namespace
{
using json = nlohmann::json;

json report(
  vtkDCDenseCorrespondence* job, const CommandLine& line, const json& landmarks, double seconds)
{
  json figures = densecorr::vtk::jobReport(job);
  figures["source"]["file"] = line.positional()[0];
  figures["target"]["file"] = line.positional()[1];
  figures["landmarks"] = landmarks;
  figures["total_seconds"] = seconds;
  return figures;
}

void printSummary(vtkDCDenseCorrespondence* job, const json& summary)
{
  std::cout << std::fixed << std::setprecision(3);
  for (int s = 0; s < vtkDCDenseCorrespondence::NUMBER_OF_STAGES; ++s)
  {
    std::cout << std::setw(26) << std::left << vtkDCDenseCorrespondence::GetStageName(s)
              << std::right << std::setw(8) << job->GetStageSeconds(s) << " s\n";
  }
  std::cout << std::setw(26) << std::left << "total" << std::right << std::setw(8)
            << summary["total_seconds"].get<double>() << " s\n";
  for (const auto& part : summary["parts"])
  {
    std::cout << "part " << part["source_part"] << " <-> " << part["target_part"] << ": stretch L2 "
              << part["source_flattening"].value("stretch_l2", 0.0) << " / "
              << part["target_flattening"].value("stretch_l2", 0.0) << ", boundary from "
              << part["boundary_from"].get<std::string>() << ", cage folds "
              << part["cage"].value("flipped", 0) << "\n";
  }
  std::cout << "flipped triangles: source " << summary["flipped_triangles"]["source"] << ", target "
            << summary["flipped_triangles"]["target"] << "\n";
}

void applyOptions(vtkDCDenseCorrespondence* job, const CutOptions& cut,
  const FlattenOptions& flatten, const AlignOptions& align)
{
  job->SetGeodesicMethod(cut.geodesicMethod);
  job->SetAllowNonDiskParts(cut.allowNonDiskParts);
  job->SetFillHoles(cut.fillHoles);
  job->SetSnap(cut.snap);
  job->SetMaximumIterations(flatten.maximumIterations);
  job->SetMinimumAngle(flatten.minimumAngle);
  job->SetMaximumAngle(flatten.maximumAngle);
  job->SetReference(align.reference);
  job->SetMaximumSteps(align.maximumSteps);
  job->SetRefine(align.refine);
  job->SetRefinementMaximumIterations(align.refinementMaximumIterations);
  job->SetRefinementRelativeDecrease(align.refinementRelativeDecrease);
  job->SetOutsideTolerance(align.outsideTolerance);
}

/// SOURCE, TARGET and the landmark files must not be --output.
void requireDistinctPaths(const CommandLine& line, const LandmarkInputs& landmarks)
{
  std::vector<std::pair<std::string, std::string>> inputs = {
    {"SOURCE", line.positional()[0]}, {"TARGET", line.positional()[1]}};
  const auto files = landmarks.files();
  inputs.insert(inputs.end(), files.begin(), files.end());
  requireDistinctFiles(inputs, {{"--output", line.required("output")}});
}

void writeMaps(vtkDCDenseCorrespondence* job, const StagedOutput& output)
{
  const std::array<std::pair<vtkPolyData*, std::string>, 2> maps{
    {{job->GetSourceOutput(), "source_to_target.vtp"},
      {job->GetTargetOutput(), "target_to_source.vtp"}}};
  densecorr::parallelFor(2,
    [&](int side)
    {
      const auto& [mesh, name] = maps[side];
      densecorr::vtk::writePolyData(mesh, output.file(name).string(), output.shownName(name));
    });
}

/// Runs the job; its error is a densecorr::Error.
void run(vtkDCDenseCorrespondence* job)
{
  Progress progress;
  progress.watch(job, "mapping");
  job->Update();
  progress.finish();
  if (*job->GetLastError())
  {
    throw Error(job->GetLastError());
  }
}
} // namespace

int runMap(const std::vector<std::string>& args)
{
  const CommandLine line(args,
    join({{"output"}, LandmarkInputs::options, CutOptions::options, FlattenOptions::options,
      AlignOptions::options}),
    join({{"pictures"}, CutOptions::flags, AlignOptions::flags}));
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
  run(job);
  writeMaps(job, output);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json summary = report(job, line, landmarks.reportValue(), seconds);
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
