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
#include "vtkDCPolyDataConversion.h"
#include "vtkDCSchema.h"

#include "densecorr/BoundaryTransfer.h"
#include "densecorr/Parallel.h"

#include <nlohmann/json.hpp>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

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
namespace schema = densecorr::vtk::schema;

/// The per-part field arrays of `mesh` named here, as JSON values for part p.
json partFigures(
  vtkPolyData* mesh, int p, const std::vector<std::pair<const char*, const char*>>& names)
{
  json figures = json::object();
  vtkFieldData* field = mesh->GetFieldData();
  for (const auto& [array, key] : names)
  {
    if (auto* strings = vtkStringArray::SafeDownCast(field->GetAbstractArray(array)))
    {
      figures[key] = strings->GetValue(p);
    }
    else if (vtkDataArray* numbers = field->GetArray(array))
    {
      const double value = numbers->GetComponent(p, 0);
      if (numbers->GetDataType() != VTK_DOUBLE && numbers->GetDataType() != VTK_FLOAT)
      {
        figures[key] = static_cast<long long>(value);
      }
      else
      {
        figures[key] = value;
      }
    }
  }
  return figures;
}

int flippedTriangles(vtkPolyData* planar)
{
  return densecorr::countFlipped(densecorr::vtk::toTriangleMesh(planar, "aligned mesh").triangles,
    densecorr::vtk::planarPoints(planar));
}

/// The map refinement's distortion figures of tuple p of the arrays named
/// `prefix` + figure + `suffix` (vtkDCSchema.h), keyed in snake case.
json distortionReport(vtkFieldData* field, const std::string& prefix, const char* suffix, int p)
{
  static const char* const keys[] = {"energy", "area_distortion_mean", "area_distortion_p90",
    "conformal_distortion_mean", "conformal_distortion_p90"};
  json figures = json::object();
  int k = 0;
  for (const auto& figure : schema::distortionFigures)
  {
    figures[keys[k++]] =
      field->GetArray((prefix + figure.name + suffix).c_str())->GetComponent(p, 0);
  }
  return figures;
}

/// Before and after the refinement: of part p, or of the whole mesh (p < 0).
json refinementReport(vtkPolyData* refined, int p)
{
  vtkFieldData* field = refined->GetFieldData();
  const std::string prefix = p < 0 ? "" : schema::PartPrefix;
  json figures = p < 0
    ? json::object()
    : partFigures(refined, p,
        {{schema::PartRefined, "refined"}, {schema::PartRefinementIterations, "iterations"},
          {schema::PartRefinementSeconds, "seconds"}});
  figures["before"] = distortionReport(field, prefix, schema::BeforeSuffix, std::max(p, 0));
  figures["after"] = distortionReport(field, prefix, schema::AfterSuffix, std::max(p, 0));
  return figures;
}

json partsReport(vtkDCDenseCorrespondence* job)
{
  vtkPolyData* segmented = job->GetSegmentedSource();
  const auto landmarks = schema::readPartLandmarks(segmented->GetFieldData());
  vtkPolyData* aligned = job->GetAlignedSource();
  vtkPolyData* alignedTarget = job->GetAlignedTarget();
  const std::vector<std::pair<const char*, const char*>> flattening = {
    {schema::PartMethod, "method"}, {schema::PartIterations, "iterations"},
    {schema::PartConverged, "converged"}, {schema::PartStretchL2, "stretch_l2"},
    {schema::PartStretchLinf, "stretch_linf"}, {schema::PartAngleErrorMean, "angle_error_mean"},
    {schema::PartAngleErrorMax, "angle_error_max"}, {schema::PartFlipped, "flipped"},
    {schema::PartSeconds, "seconds"}, {schema::PartNote, "note"}};
  json parts = json::array();
  for (std::size_t p = 0; p < landmarks.size(); ++p)
  {
    const int q =
      static_cast<int>(aligned->GetFieldData()->GetArray(schema::PartPartner)->GetComponent(p, 0));
    json part;
    part["source_part"] = p;
    part["target_part"] = q;
    part["landmarks"] = landmarks[p];
    part["source_flattening"] = partFigures(job->GetFlatSource(), static_cast<int>(p), flattening);
    part["target_flattening"] = partFigures(job->GetFlatTarget(), q, flattening);
    const bool sourceGave =
      aligned->GetFieldData()->GetArray(schema::PartGaveBoundary)->GetComponent(p, 0) > 0;
    part["boundary_from"] = sourceGave ? "source" : "target";
    part["boundary_transfer"] =
      partFigures(sourceGave ? alignedTarget : aligned, sourceGave ? q : static_cast<int>(p),
        {{schema::PartTransferFlipped, "flipped"},
          {schema::PartTransferRepaired, "repaired_vertices"},
          {schema::PartTransferLiftedEars, "lifted_ears"},
          {schema::PartTransferCommonDisk, "common_disk"}});
    part["cage"] = partFigures(aligned, static_cast<int>(p),
      {{schema::PartInteriorLandmarks, "interior_landmarks"},
        {schema::PartCageVertices, "cage_vertices"}, {schema::PartCageTriangles, "cage_triangles"},
        {schema::PartCageSteinerVertices, "steiner_vertices"},
        {schema::PartCageSplitTriangles, "split_triangles"},
        {schema::PartCageSplitPoints, "split_points"}, {schema::PartCageSteps, "steps"},
        {schema::PartCageFlipped, "flipped"}, {schema::PartCageConverged, "converged"},
        {schema::PartLandmarkResidualBefore, "landmark_residual_before"},
        {schema::PartLandmarkResidualAfter, "landmark_residual_after"}});
    part["refinement"] =
      job->GetRefine() ? refinementReport(aligned, static_cast<int>(p)) : json(nullptr);
    parts.push_back(part);
  }
  return parts;
}

json extractionReport(vtkPolyData* mapped)
{
  json figures = json::object();
  vtkFieldData* field = mapped->GetFieldData();
  for (int a = 0; a < field->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = field->GetArray(a);
    if (array && array->GetNumberOfTuples() == 1 && array->GetName())
    {
      figures[array->GetName()] = array->GetComponent(0, 0);
    }
  }
  return figures;
}

/// The parameters the job ran with, named as the Python keywords and valued
/// as the command line's options.
json parametersReport(vtkDCDenseCorrespondence* job)
{
  static const char* const references[] = {"lower-distortion", "source", "target"};
  return json{{"geodesic_method",
                job->GetGeodesicMethod() == vtkDCPathCutter::SMOOTH ? "smooth" : "edge-dijkstra"},
    {"allow_non_disk_parts", job->GetAllowNonDiskParts()}, {"fill_holes", job->GetFillHoles()},
    {"snap", job->GetSnap()}, {"maximum_iterations", job->GetMaximumIterations()},
    {"minimum_angle", job->GetMinimumAngle()}, {"maximum_angle", job->GetMaximumAngle()},
    {"reference", references[job->GetReference()]}, {"maximum_steps", job->GetMaximumSteps()},
    {"refine", job->GetRefine()},
    {"refinement_maximum_iterations", job->GetRefinementMaximumIterations()},
    {"refinement_relative_decrease", job->GetRefinementRelativeDecrease()},
    {"outside_tolerance",
      job->GetOutsideTolerance() == VTK_DOUBLE_MAX ? json("off")
                                                   : json(job->GetOutsideTolerance())}};
}

json report(
  vtkDCDenseCorrespondence* job, const CommandLine& line, const json& landmarks, double seconds)
{
  json stages = json::array();
  for (int s = 0; s < vtkDCDenseCorrespondence::NUMBER_OF_STAGES; ++s)
  {
    stages.push_back(
      {{"stage", vtkDCDenseCorrespondence::GetStageName(s)}, {"seconds", job->GetStageSeconds(s)}});
  }
  auto meshReport = [](const std::string& file, vtkPolyData* mapped, vtkPolyData* aligned)
  {
    json holes = json::array();
    if (vtkDataArray* edges = aligned->GetFieldData()->GetArray("FilledHoleEdges"))
    {
      for (vtkIdType h = 0; h < edges->GetNumberOfTuples(); ++h)
      {
        holes.push_back(static_cast<int>(edges->GetComponent(h, 0)));
      }
    }
    return json{{"file", file}, {"points", mapped->GetNumberOfPoints()},
      {"triangles", mapped->GetNumberOfCells()}, {"filled_hole_edges", holes}};
  };
  return json{{"format", "densecorr-report"}, {"version", 1},
    {"source", meshReport(line.positional()[0], job->GetSourceOutput(), job->GetAlignedSource())},
    {"target", meshReport(line.positional()[1], job->GetTargetOutput(), job->GetAlignedTarget())},
    {"landmarks", landmarks}, {"parameters", parametersReport(job)}, {"stages", stages},
    {"total_seconds", seconds}, {"parts", partsReport(job)},
    {"map_refinement",
      job->GetRefine() ? refinementReport(job->GetAlignedSource(), -1) : json(nullptr)},
    {"flipped_triangles",
      {{"source", flippedTriangles(job->GetAlignedSource())},
        {"target", flippedTriangles(job->GetAlignedTarget())}}},
    {"extraction",
      {{"source_to_target", extractionReport(job->GetSourceOutput())},
        {"target_to_source", extractionReport(job->GetTargetOutput())}}}};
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
