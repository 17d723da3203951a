// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr batch: one template mapped to many targets, the template's cut
// and flattening made once.
#include "BatchManifest.h"
#include "BatchRanks.h"
#include "BatchShapeModel.h"
#include "CommandLine.h"
#include "Commands.h"
#include "MapJob.h"
#include "Output.h"
#include "Pictures.h"

#include "vtkDCDenseCorrespondence.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/FileWriting.h"
#include "densecorr/Landmarks.h"
#include "densecorr/MarkupsLandmarks.h"

#include <nlohmann/json.hpp>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace densecorr::app
{

const char* const batchUsage =
  "usage: densecorr batch TEMPLATE --landmarks T.json --targets MANIFEST.csv --output DIR\n"
  "                       [--shape-model [--pictures]] [cut, flatten, align and\n"
  "                       correspondence options]\n"
  "\n"
  "Maps the template mesh TEMPLATE to every target of MANIFEST.csv, a CSV with the header\n"
  "mesh,landmarks,id and a row per target (paths relative to the manifest; id, the\n"
  "output's name, defaults to the mesh's file stem). T.json's source side is the\n"
  "template's landmarks, its closed paths the paths; each target's landmark file gives\n"
  "that target's side: a densecorr landmark file (whose source side, if given, is the\n"
  "template's) or 3D Slicer markups, .fcsv or CSV, matched by name.\n"
  "The template is cut and flattened once, for all targets. Each target's map goes to\n"
  "DIR/<id>/ as densecorr map writes it, whole or not at all; DIR/batch.csv has a line\n"
  "per target (status, times, folds, error) and DIR/batch_summary.json the totals. A\n"
  "target that fails is reported and the others go on (exit status 1); run the same\n"
  "command again to resume: targets already mapped are kept.\n"
  "--shape-model: the mapped targets as the template's mesh at their shapes, aligned by\n"
  "generalised Procrustes (rigid, and with scale), their mean, PCA modes and scores in\n"
  "DIR/shape_model/; --pictures draws the first modes at +-2 sd (needs a display).\n"
  "The options are densecorr map's:\n"
  "\n" DENSECORR_CUT_OPTIONS_HELP DENSECORR_SLIT_OPTIONS_HELP DENSECORR_FLATTEN_OPTIONS_HELP
    DENSECORR_ALIGN_OPTIONS_HELP;

namespace
{
using json = nlohmann::json;
namespace fs = std::filesystem;

/// What became of one target, a line of batch.csv.
struct TargetResult
{
  std::string status; ///< "mapped", "done earlier" or "failed"
  double seconds = 0.0;
  /// The template's cut and flattening, in this run (0 when reused).
  double templateSeconds = 0.0;
  int flippedSource = 0;
  int flippedTarget = 0;
  std::string error;
};

/// DIR: made when missing; an existing one must be empty or a batch's.
void prepareBatchDirectory(const fs::path& directory)
{
  std::error_code error;
  if (fs::exists(directory, error))
  {
    if (!fs::is_directory(directory, error))
    {
      throw Error(directory.string() + ": exists and is not a directory");
    }
    if (!fs::is_empty(directory, error) && !fs::exists(directory / "batch.csv", error))
    {
      throw Error(directory.string() +
        ": exists and is not a densecorr batch directory (it has no batch.csv); nothing was "
        "done. Give a new directory, or the one of an earlier batch to resume it");
    }
    return;
  }
  fs::create_directories(directory, error);
  if (error)
  {
    throw Error(directory.string() + ": cannot be made (" + error.message() + ")");
  }
}

/// The pair's landmarks: the template's with the target's, by name.
std::shared_ptr<const LandmarkFile> pairedLandmarks(
  const LandmarkFile& templateFile, const std::string& targetFile)
{
  return std::make_shared<const LandmarkFile>(meshLandmarkFormatOf(targetFile)
      ? pairWithTemplate(templateFile, readMeshLandmarks(targetFile))
      : pairWithTemplate(templateFile, readLandmarks(targetFile)));
}

/// A target mapped earlier: its figures from its report.json, or none when
/// that is not a densecorr report (then the target is mapped again).
std::optional<TargetResult> doneEarlier(const fs::path& report)
{
  std::ifstream in(report);
  const json figures = json::parse(in, nullptr, false);
  if (!figures.is_object() || figures.value("format", json()) != "densecorr-report")
  {
    return std::nullopt;
  }
  const auto number = [](const json& value, const char* key)
  {
    const auto found = value.is_object() ? value.find(key) : value.end();
    return found != value.end() && found->is_number() ? found->get<double>() : 0.0;
  };
  const json flipped = figures.value("flipped_triangles", json::object());
  TargetResult result{"done earlier"};
  result.seconds = number(figures, "total_seconds");
  result.flippedSource = static_cast<int>(number(flipped, "source"));
  result.flippedTarget = static_cast<int>(number(flipped, "target"));
  return result;
}

TargetResult mapTarget(vtkDCDenseCorrespondence* job, const LandmarkFile& templateFile,
  const BatchTarget& target, const fs::path& directory, const std::string& templateMesh)
{
  const auto start = std::chrono::steady_clock::now();
  const auto landmarks = pairedLandmarks(templateFile, target.landmarks);
  StagedOutput output(directory / target.id, StagedOutput::Kind::Directory);
  job->SetTargetData(densecorr::vtk::readMesh(target.mesh));
  job->SetLandmarks(landmarks);
  runJob(job, target.id);
  writeMaps(job, output);
  TargetResult result{"mapped"};
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const json summary = mapReport(job, templateMesh, target.mesh,
    {{"template", templateFile.fileName}, {"target", target.landmarks}}, result.seconds);
  output.writeText("report.json", summary.dump(2) + "\n");
  output.commit();
  result.templateSeconds = job->GetStageSeconds(vtkDCDenseCorrespondence::CUT_SOURCE) +
    job->GetStageSeconds(vtkDCDenseCorrespondence::FLATTEN_SOURCE);
  result.flippedSource = summary["flipped_triangles"]["source"];
  result.flippedTarget = summary["flipped_triangles"]["target"];
  return result;
}

void writeBatchTable(const fs::path& directory, const std::vector<BatchTarget>& targets,
  const std::vector<TargetResult>& results)
{
  std::ostringstream table;
  table
    << "id,status,mesh,landmarks,seconds,template_seconds,flipped_source,flipped_target,error\n";
  for (std::size_t t = 0; t < results.size(); ++t)
  {
    const TargetResult& r = results[t];
    if (r.status.empty())
    {
      continue;
    }
    table << csvField(targets[t].id) << "," << r.status << "," << csvField(targets[t].mesh) << ","
          << csvField(targets[t].landmarks) << "," << r.seconds << "," << r.templateSeconds << ","
          << r.flippedSource << "," << r.flippedTarget << "," << csvField(r.error) << "\n";
  }
  replaceWholeFile((directory / "batch.csv").string(), table.str());
}

json batchSummary(const std::vector<TargetResult>& results, const std::string& templateMesh,
  const LandmarkFile& templateFile, double seconds)
{
  json counts = {{"mapped", 0}, {"done earlier", 0}, {"failed", 0}};
  double templateSeconds = 0.0;
  for (const TargetResult& result : results)
  {
    counts[result.status] = counts[result.status].get<int>() + 1;
    templateSeconds = std::max(templateSeconds, result.templateSeconds);
  }
  // Each rank cuts and flattens the template for its first target; every
  // other target would have spent as long on it, had it not been reused.
  int paid = 0;
  double spent = 0.0;
  for (const TargetResult& result : results)
  {
    if (result.status == "mapped")
    {
      paid += result.templateSeconds > 0.5 * templateSeconds ? 1 : 0;
      spent += result.templateSeconds;
    }
  }
  const int reusedBy = counts["mapped"].get<int>() - paid;
  const double saved = std::max(0.0, (reusedBy + paid) * templateSeconds - spent);
  return {{"format", "densecorr-batch"}, {"version", 1}, {"template", templateMesh},
    {"landmarks", templateFile.fileName}, {"targets", results.size()}, {"mapped", counts["mapped"]},
    {"done_earlier", counts["done earlier"]}, {"failed", counts["failed"]},
    {"total_seconds", seconds}, {"template_seconds", templateSeconds},
    {"template_reused_by", reusedBy}, {"saved_seconds", saved}};
}

/// The shape model of the targets mapped (now or earlier), or the reason
/// there is none.
json shapeModelOf(const fs::path& directory, const std::vector<BatchTarget>& targets,
  const std::vector<TargetResult>& results, vtkPolyData* templateMesh, bool pictures)
{
  std::vector<std::string> mapped;
  for (std::size_t t = 0; t < targets.size(); ++t)
  {
    if (results[t].status != "failed")
    {
      mapped.push_back(targets[t].id);
    }
  }
  try
  {
    return writeShapeModel(directory, mapped, templateMesh, pictures);
  }
  catch (const Error& failure)
  {
    std::cerr << "densecorr batch: shape model: " << failure.what() << "\n";
    return {{"error", failure.what()}};
  }
}

/// The template's landmarks and paths: T.json's source side, or a file of
/// the template's own landmarks.
LandmarkFile readTemplateLandmarks(const std::string& fileName)
{
  return meshLandmarkFormatOf(fileName) ? landmarkFileOf(readMeshLandmarks(fileName))
                                        : readLandmarks(fileName);
}

TargetResult runTarget(vtkDCDenseCorrespondence* job, const LandmarkFile& templateFile,
  const BatchTarget& target, const fs::path& directory, const std::string& templateMesh)
{
  std::error_code error;
  if (fs::exists(directory / target.id / "report.json", error))
  {
    if (const auto earlier = doneEarlier(directory / target.id / "report.json"))
    {
      return *earlier;
    }
  }
  try
  {
    return mapTarget(job, templateFile, target, directory, templateMesh);
  }
  catch (const Error& failure)
  {
    std::cerr << "densecorr batch: " << target.where << " (" << target.id << "): " << failure.what()
              << "\n";
    TargetResult result{"failed"};
    result.error = failure.what();
    return result;
  }
}

/// What one rank maps: the targets the counter hands it, one at a time.
void mapHandedTargets(BatchRanks& ranks, vtkDCDenseCorrespondence* job,
  const LandmarkFile& templateFile, const std::vector<BatchTarget>& targets,
  const fs::path& directory, const std::string& templateMesh, std::vector<TargetResult>& results)
{
  const int count = static_cast<int>(targets.size());
  int done = 0;
  for (int t = ranks.nextTarget(); t < count; t = ranks.nextTarget())
  {
    results[t] = runTarget(job, templateFile, targets[t], directory, templateMesh);
    std::cout << (ranks.size() > 1 ? "[rank " + std::to_string(ranks.rank()) + "] " : "") << "["
              << ++done << "/" << count << "] " << targets[t].id << ": " << results[t].status
              << " (" << results[t].seconds << " s)" << std::endl;
    if (ranks.size() == 1)
    {
      // An interrupted batch leaves a table of what it did.
      writeBatchTable(directory, targets, results);
    }
  }
}

json resultsText(const std::vector<TargetResult>& results)
{
  json mine = json::array();
  for (std::size_t t = 0; t < results.size(); ++t)
  {
    const TargetResult& r = results[t];
    if (!r.status.empty())
    {
      mine.push_back(
        {t, r.status, r.seconds, r.templateSeconds, r.flippedSource, r.flippedTarget, r.error});
    }
  }
  return mine;
}

/// Every rank's results, on rank 0.
void gatherResults(const BatchRanks& ranks, std::vector<TargetResult>& results)
{
  for (const std::string& text : ranks.gather(resultsText(results).dump()))
  {
    for (const json& r : json::parse(text))
    {
      results[r[0].get<std::size_t>()] = {r[1], r[2], r[3], r[4], r[5], r[6]};
    }
  }
}

/// Rank 0's end of the batch: the table, the summary and the shape model.
int finishBatch(const CommandLine& line, const fs::path& directory,
  const std::vector<BatchTarget>& targets, const std::vector<TargetResult>& results,
  const LandmarkFile& templateFile, vtkPolyData* templatePolyData, double seconds)
{
  writeBatchTable(directory, targets, results);
  json summary = batchSummary(results, line.positional()[0], templateFile, seconds);
  if (line.has("shape-model"))
  {
    summary["shape_model"] =
      shapeModelOf(directory, targets, results, templatePolyData, line.has("pictures"));
  }
  replaceWholeFile((directory / "batch_summary.json").string(), summary.dump(2) + "\n");
  std::cout << summary["mapped"] << " mapped, " << summary["done_earlier"] << " done earlier, "
            << summary["failed"] << " failed; the template's cut and flattening ("
            << summary["template_seconds"] << " s) reused by " << summary["template_reused_by"]
            << " targets, saving " << summary["saved_seconds"] << " s\n";
  const bool modelFailed =
    summary.contains("shape_model") && summary["shape_model"].contains("error");
  return summary["failed"].get<int>() == 0 && !modelFailed ? 0 : 1;
}

/// The command line, checked before any work.
CommandLine batchCommandLine(const std::vector<std::string>& args)
{
  CommandLine line(args,
    join({{"output", "landmarks", "targets"}, CutOptions::options, FlattenOptions::options,
      AlignOptions::options}),
    join(
      {{"shape-model", "pictures"}, CutOptions::flags, CutOptions::jobFlags, AlignOptions::flags}));
  if (line.positional().size() != 1)
  {
    throw UsageError{"expected one template mesh: TEMPLATE"};
  }
  if (line.has("pictures") && !line.has("shape-model"))
  {
    throw UsageError{"--pictures draws the shape model's modes: it goes with --shape-model"};
  }
  requireDistinctFiles(
    {{"TEMPLATE", line.positional()[0]}, {"--landmarks", line.required("landmarks")},
      {"--targets", line.required("targets")}},
    {{"--output", fs::absolute(line.required("output")).string()}});
  return line;
}
} // namespace

int runBatch(const std::vector<std::string>& args)
{
  const CommandLine line = batchCommandLine(args);
  const CutOptions cut(line);
  const FlattenOptions flatten(line);
  const AlignOptions align(line);
  BatchRanks ranks;
  const std::string templateMesh = line.positional()[0];
  const fs::path directory = fs::absolute(line.required("output"));
  const LandmarkFile templateFile = readTemplateLandmarks(line.required("landmarks"));
  const std::vector<BatchTarget> targets = readBatchManifest(line.required("targets"));
  if (line.has("pictures"))
  {
    requireDisplay();
  }
  if (ranks.rank() == 0)
  {
    prepareBatchDirectory(directory);
  }
  ranks.barrier();
  const auto start = std::chrono::steady_clock::now();
  const vtkSmartPointer<vtkPolyData> templatePolyData = densecorr::vtk::readMesh(templateMesh);
  vtkNew<vtkDCDenseCorrespondence> job;
  job->SetSourceData(templatePolyData);
  applyOptions(job, cut, flatten, align);
  std::vector<TargetResult> results(targets.size());
  mapHandedTargets(ranks, job, templateFile, targets, directory, templateMesh, results);
  gatherResults(ranks, results);
  const int status = ranks.rank() != 0
    ? 0
    : finishBatch(line, directory, targets, results, templateFile, templatePolyData,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return ranks.broadcast(status);
}

} // namespace densecorr::app
