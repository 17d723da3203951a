// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr evaluate: stage 6, the isopoint error of a mapping directory and,
// with ground truth, Kim et al. 2011's geodesic error.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Pictures.h"
#include "Progress.h"

#include "vtkDCIsopointEvaluator.h"
#include "vtkDCPolyDataConversion.h"

#include "densecorr/ErrorStatistics.h"
#include "densecorr/GroundTruth.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

namespace densecorr::app
{

const char* const evaluateUsage =
  "usage: densecorr evaluate --mapping DIR --output EVALDIR\n"
  "                          [--landmarks L.json [--seed NAME] | --seed-vertex N]\n"
  "                          [--isocurves 10] [--distance auto|exact|heat]\n"
  "                          [--ground-truth GT.csv [--sample 1000]] [--pictures]\n"
  "\n"
  "Evaluates the mapping in DIR (source_to_target.vtp, target_to_source.vtp, as\n"
  "'densecorr map' writes them). Isocurves of geodesic distance from the seed on the\n"
  "source (a landmark's source location: NAME, or the file's first; or vertex N;\n"
  "vertex 0 without either) give isopoints, carried to the target; the isopoint error\n"
  "is measured on the deformed target (target vertices at their images on the source).\n"
  "With --ground-truth (docs/FORMATS.md), also the geodesic distance on the\n"
  "target between mapped and true points over sqrt(target area), on a reproducible\n"
  "sample of --sample source vertices (0: all).\n"
  "\n"
  "EVALDIR gets source_isopoints.vtp, target_isopoints.vtp, deformed_target.vtp\n"
  "(VertexColor: the source's position colours through the map), deformed_source.vtp\n"
  "(SeedDistance, VertexColor, GroundTruthError), isopoint_errors.csv (sorted),\n"
  "summary.json, with ground truth ground_truth_cumulative.csv; with --pictures (needs\n"
  "a display: xvfb-run -a) isopoint_errors.png, ground_truth_cumulative.png,\n"
  "vertex_colouring.png (the target), ground_truth_error.png. It appears only if all succeeds.\n";

namespace
{
double field(vtkPolyData* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetComponent(0, component) : std::numeric_limits<double>::quiet_NaN();
}

Eigen::VectorXd pointValues(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetPointData()->GetArray(name);
  Eigen::VectorXd values(array ? array->GetNumberOfTuples() : 0);
  for (Eigen::Index i = 0; i < values.size(); ++i)
  {
    values[i] = array->GetComponent(i, 0);
  }
  return values;
}

/// The measured ground-truth errors (NaN marks vertices not sampled).
Eigen::VectorXd sampledErrors(vtkPolyData* deformedSource)
{
  const Eigen::VectorXd all = pointValues(deformedSource, "GroundTruthError");
  std::vector<double> kept;
  for (const double e : all)
  {
    if (!std::isnan(e))
    {
      kept.push_back(e);
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(kept.data(), static_cast<Eigen::Index>(kept.size()));
}

/// The deformed target back at its own positions (TargetPosition), so that
/// the carried colours show the map on the target's shape.
vtkSmartPointer<vtkPolyData> atTargetPositions(vtkPolyData* deformed)
{
  auto target = vtkSmartPointer<vtkPolyData>::New();
  target->ShallowCopy(deformed);
  vtkNew<vtkPoints> points;
  points->SetData(deformed->GetPointData()->GetArray("TargetPosition"));
  target->SetPoints(points);
  return target;
}

/// The statistics as a JSON object; `within` adds the fractions within
/// Kim et al.'s thresholds (meaningful for errors over sqrt(area)).
/// A number as JSON: JSON has no NaN or infinity (a statistic of no values
/// is not a number), so those are null.
std::string jsonNumber(double value)
{
  if (!std::isfinite(value))
  {
    return "null";
  }
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return out.str();
}

std::string statisticsJson(const ErrorStatistics& s, const char* indent, bool within)
{
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  out << "{\n"
      << indent << "  \"count\": " << s.count << ",\n"
      << indent << "  \"mean\": " << jsonNumber(s.mean) << ",\n"
      << indent << "  \"median\": " << jsonNumber(s.median) << ",\n"
      << indent << "  \"p90\": " << jsonNumber(s.p90) << ",\n"
      << indent << "  \"max\": " << jsonNumber(s.max);
  if (within)
  {
    out << ",\n" << indent << "  \"within\": {";
    const char* separator = "";
    for (const double t : groundTruthThresholds)
    {
      std::ostringstream key;
      key << t;
      out << separator << "\"" << key.str() << "\": " << jsonNumber(s.fractionWithin(t));
      separator = ", ";
    }
    out << "}";
  }
  out << "\n" << indent << "}";
  return out.str();
}

/// The cumulative curve: fraction of errors at or below each error.
std::string cumulativeCsv(const ErrorStatistics& s)
{
  std::ostringstream out;
  out << "error,fraction\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (int i = 0; i < s.count; ++i)
  {
    out << s.sorted[i] << "," << static_cast<double>(i + 1) / s.count << "\n";
  }
  return out.str();
}

void configure(vtkDCIsopointEvaluator* evaluator, const CommandLine& line)
{
  if (line.has("seed-vertex") && (line.has("landmarks") || line.has("seed")))
  {
    throw UsageError{"give the seed as --landmarks [--seed NAME] or as --seed-vertex, not both"};
  }
  if (line.has("seed") && !line.has("landmarks"))
  {
    throw UsageError{"--seed names a landmark: give the landmark file with --landmarks"};
  }
  if (line.has("sample") && !line.has("ground-truth"))
  {
    throw UsageError{"--sample is the ground-truth sample size: it needs --ground-truth"};
  }
  if (line.has("landmarks"))
  {
    evaluator->SetLandmarkFileName(line.value("landmarks", "").c_str());
    evaluator->SetSeedLandmark(line.value("seed", "").c_str());
  }
  evaluator->SetSeedVertex(line.integer("seed-vertex", -1, 0, std::numeric_limits<int>::max()));
  evaluator->SetNumberOfIsocurves(line.integer("isocurves", 10, 1, 1000));
  const std::string method = line.choice("distance", {"auto", "exact", "heat"}, "auto");
  evaluator->SetDistanceMethod(method == "exact" ? vtkDCIsopointEvaluator::EXACT
      : method == "heat"                         ? vtkDCIsopointEvaluator::HEAT
                                                 : vtkDCIsopointEvaluator::AUTOMATIC);
  if (line.has("ground-truth"))
  {
    evaluator->SetGroundTruthFileName(line.value("ground-truth", "").c_str());
    evaluator->SetGroundTruthSampleSize(
      line.integer("sample", 1000, 0, std::numeric_limits<int>::max()));
  }
}

void printSummary(const ErrorStatistics& isopoints, const ErrorStatistics* truth, double area)
{
  std::cout << std::setprecision(4) << "isopoints: " << isopoints.count << ", error mean "
            << isopoints.mean << ", median " << isopoints.median << ", max " << isopoints.max
            << " (over sqrt(source area): mean " << isopoints.mean / std::sqrt(area) << ")\n";
  if (truth)
  {
    std::cout << "ground truth: " << truth->count << " vertices, error mean " << truth->mean
              << ", median " << truth->median << ", p90 " << truth->p90 << ", max " << truth->max
              << "; within 0.025 / 0.05 / 0.10: " << truth->fractionWithin(0.025) << " / "
              << truth->fractionWithin(0.05) << " / " << truth->fractionWithin(0.10) << "\n";
  }
}
} // namespace

int runEvaluate(const std::vector<std::string>& args)
{
  const CommandLine line(args,
    {"mapping", "output", "landmarks", "seed", "seed-vertex", "isocurves", "distance",
      "ground-truth", "sample"},
    {"pictures"});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional().front() + "'"};
  }
  const std::filesystem::path mapping = line.required("mapping");
  vtkNew<vtkDCIsopointEvaluator> evaluator;
  configure(evaluator, line);
  if (line.has("pictures"))
  {
    requireDisplay();
  }
  std::vector<std::pair<std::string, std::string>> inputs = {{"--mapping", mapping.string()}};
  for (const char* option : {"landmarks", "ground-truth"})
  {
    if (line.has(option))
    {
      inputs.emplace_back(std::string("--") + option, line.value(option, ""));
    }
  }
  requireDistinctFiles(inputs, {{"--output", line.required("output")}});
  StagedOutput output(line.required("output"), StagedOutput::Kind::Directory);
  Progress progress;
  evaluator->SetInputData(0, densecorr::vtk::readMesh((mapping / "source_to_target.vtp").string()));
  evaluator->SetInputData(1, densecorr::vtk::readMesh((mapping / "target_to_source.vtp").string()));
  progress.watch(evaluator, "evaluating");
  evaluator->Update();
  progress.finish();
  if (*evaluator->GetLastError())
  {
    throw Error(mapping.string() + ": " + evaluator->GetLastError());
  }

  vtkPolyData* sourcePoints = evaluator->GetOutput(0);
  vtkPolyData* deformedSource = evaluator->GetOutput(3);
  const std::pair<vtkPolyData*, const char*> meshes[] = {{sourcePoints, "source_isopoints.vtp"},
    {evaluator->GetOutput(1), "target_isopoints.vtp"},
    {evaluator->GetOutput(2), "deformed_target.vtp"}, {deformedSource, "deformed_source.vtp"}};
  for (const auto& [mesh, name] : meshes)
  {
    densecorr::vtk::writePolyData(mesh, output.file(name).string(), output.shownName(name));
  }

  const ErrorStatistics isopoints = summarizeErrors(pointValues(sourcePoints, "IsopointError"));
  const bool hasTruth = line.has("ground-truth");
  const ErrorStatistics truth = summarizeErrors(sampledErrors(deformedSource));
  const double area = field(sourcePoints, "SourceArea");

  std::ostringstream json;
  json << std::setprecision(std::numeric_limits<double>::max_digits10) << "{\n"
       << "  \"format\": \"densecorr-evaluation\",\n  \"version\": 1,\n"
       << "  \"isocurves\": " << evaluator->GetNumberOfIsocurves() << ",\n"
       << "  \"seed_point\": [" << jsonNumber(field(sourcePoints, "SeedPoint", 0)) << ", "
       << jsonNumber(field(sourcePoints, "SeedPoint", 1)) << ", "
       << jsonNumber(field(sourcePoints, "SeedPoint", 2))
       << "],\n  \"source_area\": " << jsonNumber(area) << ",\n"
       << "  \"isopoint_error\": " << statisticsJson(isopoints, "  ", false);
  if (hasTruth)
  {
    json << ",\n  \"ground_truth_error\": " << statisticsJson(truth, "  ", true);
  }
  json << "\n}\n";
  output.writeText("summary.json", json.str());

  std::ostringstream sorted;
  sorted << "rank,isopoint_error\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (int i = 0; i < isopoints.count; ++i)
  {
    sorted << i << "," << isopoints.sorted[i] << "\n";
  }
  output.writeText("isopoint_errors.csv", sorted.str());
  if (hasTruth)
  {
    output.writeText("ground_truth_cumulative.csv", cumulativeCsv(truth));
  }

  if (line.has("pictures"))
  {
    writePlot(output.file("isopoint_errors.png").string(),
      Eigen::VectorXd::LinSpaced(isopoints.count, 0, isopoints.count - 1), isopoints.sorted,
      "Isopoint error, sorted", "isopoint (rank)", "error");
    writeMeshPicture(output.file("vertex_colouring.png").string(),
      atTargetPositions(evaluator->GetOutput(2)), "VertexColor",
      "Target, coloured by source position through the map");
    if (hasTruth)
    {
      writePlot(output.file("ground_truth_cumulative.png").string(), truth.sorted,
        Eigen::VectorXd::LinSpaced(truth.count, 1, truth.count) / truth.count,
        "Ground-truth error, cumulative", "geodesic error / sqrt(area)", "fraction");
      writeMeshPicture(output.file("ground_truth_error.png").string(), deformedSource,
        "GroundTruthError", "Deformed source, ground-truth error");
    }
  }
  output.commit();
  printSummary(isopoints, hasTruth ? &truth : nullptr, area);
  return 0;
}

} // namespace densecorr::app
