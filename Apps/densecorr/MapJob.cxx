// SPDX-License-Identifier: GPL-3.0-or-later
// What densecorr map and densecorr batch share: one pair's job, its files
// and its report.
#include "MapJob.h"

#include "Progress.h"

#include "vtkDCJobReport.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/Parallel.h"

#include <vtkPolyData.h>

#include <array>
#include <iomanip>
#include <iostream>
#include <utility>

namespace densecorr::app
{

using json = nlohmann::json;

json mapReport(vtkDCDenseCorrespondence* job, const std::string& sourceFile,
  const std::string& targetFile, const json& landmarks, double seconds)
{
  json figures = densecorr::vtk::jobReport(job);
  figures["source"]["file"] = sourceFile;
  figures["target"]["file"] = targetFile;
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
  job->SetAutomaticSlits(cut.automaticSlits);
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

void runJob(vtkDCDenseCorrespondence* job, const std::string& what)
{
  Progress progress;
  progress.watch(job, what);
  job->Update();
  progress.finish();
  if (*job->GetLastError())
  {
    throw Error(job->GetLastError());
  }
}
} // namespace densecorr::app
