// SPDX-License-Identifier: GPL-3.0-or-later
// densecorr benchmark: the suite mapped and measured, case by case, through
// the same code as `densecorr map` and `densecorr evaluate --ground-truth`.
#include "CommandLine.h"
#include "Commands.h"
#include "Output.h"
#include "Suite.h"

#include "vtkDCDenseCorrespondence.h"

#include "densecorr/MeshValidation.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>

namespace densecorr::app
{

const char* const benchmarkUsage =
  "usage: densecorr benchmark [--size small|full] [--output DIR] [--table FILE.md|FILE.csv]\n"
  "                           [--sample 1000] [--refine] [--no-automatic-slits] [--verbose]\n"
  "\n"
  "Runs the suite of 'densecorr suite': writes each case, maps it as 'densecorr map'\n"
  "does, evaluates the mapping as 'densecorr evaluate --ground-truth' does, and prints\n"
  "a table: vertices, genus, landmarks, seconds per stage, flipped triangles (both\n"
  "aligned flattenings), isopoint error (mean, over sqrt(source area)) and ground-truth\n"
  "error (mean and 90th percentile over --sample source vertices, over sqrt(target\n"
  "area)). The target: a mean ground-truth error under 0.02 and no flipped triangle.\n"
  "--output DIR keeps every case (DIR/CASE/ as 'densecorr suite' writes it, with map/\n"
  "and evaluation/); without it the cases go to a temporary directory, removed at the\n"
  "end. --refine maps with 'densecorr map --refine', --no-automatic-slits with "
  "'densecorr map --no-automatic-slits'. --table also writes the table, as Markdown "
  "(.md) or CSV (.csv). --verbose shows\n"
  "map's and evaluate's own summaries. A case that fails is reported in the table and\n"
  "the others still run; the exit status is then 1.\n";

namespace
{
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::array<const char*, 6> stageColumns = {
  "cut", "flatten", "boundary", "cage", "refine", "extract"};

/// What the table shows of one case.
struct CaseResult
{
  std::string name;
  int sourceVertices = 0;
  int targetVertices = 0;
  std::string genus;
  int landmarks = 0;
  int paths = 0;
  /// Seconds of stageColumns (each stage of both sides together), the whole
  /// map, the evaluation.
  std::array<double, stageColumns.size()> seconds{};
  double mapSeconds = 0.0;
  double evaluateSeconds = 0.0;
  int flipped = 0;
  double isopointError = 0.0;
  double truthMean = 0.0;
  double truthP90 = 0.0;
  /// Why the case failed; empty when it ran.
  std::string failure;

  bool meetsTarget() const { return failure.empty() && flipped == 0 && truthMean < 0.02; }
};

/// The table's stage (column) of each vtkDCDenseCorrespondence stage.
int stageColumn(int stage)
{
  switch (stage)
  {
    case vtkDCDenseCorrespondence::CUT_SOURCE:
    case vtkDCDenseCorrespondence::CUT_TARGET:
      return 0;
    case vtkDCDenseCorrespondence::FLATTEN_SOURCE:
    case vtkDCDenseCorrespondence::FLATTEN_TARGET:
      return 1;
    case vtkDCDenseCorrespondence::BOUNDARY_TRANSFER:
      return 2;
    case vtkDCDenseCorrespondence::CAGE_DEFORMATION:
      return 3;
    case vtkDCDenseCorrespondence::MAP_REFINEMENT:
      return 4;
    default:
      return 5;
  }
}

/// Keeps a command's standard output from the table, unless --verbose.
class QuietOutput
{
public:
  explicit QuietOutput(bool quiet)
    : saved_(quiet ? std::cout.rdbuf(sink_.rdbuf()) : nullptr)
  {
  }
  ~QuietOutput()
  {
    if (saved_)
    {
      std::cout.rdbuf(saved_);
    }
  }
  QuietOutput(const QuietOutput&) = delete;
  QuietOutput& operator=(const QuietOutput&) = delete;

private:
  std::ostringstream sink_;
  std::streambuf* saved_;
};

json readJson(const std::filesystem::path& file)
{
  std::ifstream in(file);
  if (!in)
  {
    throw Error(file.string() + ": could not be read");
  }
  return json::parse(in);
}

/// Runs `command` with args as the command line would, timed.
double timed(int (*command)(const std::vector<std::string>&), const std::vector<std::string>& args)
{
  const auto start = Clock::now();
  command(args);
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct BenchmarkOptions
{
  /// --sample, as evaluate takes it.
  std::string sample;
  bool refine = false;
  bool automaticSlits = true;
  bool verbose = false;
};

/// Maps and evaluates case c, written in directory; fills the figures of
/// result from the commands' report.json and summary.json.
void measure(const SuiteCaseFiles& files, const std::filesystem::path& directory,
  const BenchmarkOptions& options, CaseResult& result)
{
  const QuietOutput quiet(!options.verbose);
  const std::filesystem::path map = directory / "map";
  const std::filesystem::path evaluation = directory / "evaluation";
  std::vector<std::string> mapArguments = {files.source.string(), files.target.string(),
    "--landmarks", files.landmarks.string(), "--output", map.string()};
  if (options.refine)
  {
    mapArguments.push_back("--refine");
  }
  if (!options.automaticSlits)
  {
    mapArguments.push_back("--no-automatic-slits");
  }
  result.mapSeconds = timed(runMap, mapArguments);
  result.evaluateSeconds = timed(runEvaluate,
    {"--mapping", map.string(), "--landmarks", files.landmarks.string(), "--ground-truth",
      files.groundTruth.string(), "--sample", options.sample, "--output", evaluation.string()});
  const json report = readJson(map / "report.json");
  const json& stages = report.at("stages");
  for (std::size_t s = 0; s < stages.size(); ++s)
  {
    result.seconds[stageColumn(static_cast<int>(s))] += stages[s].at("seconds").get<double>();
  }
  result.flipped = report.at("flipped_triangles").at("source").get<int>() +
    report.at("flipped_triangles").at("target").get<int>();
  const json summary = readJson(evaluation / "summary.json");
  result.isopointError = summary.at("isopoint_error").at("mean").get<double>() /
    std::sqrt(summary.at("source_area").get<double>());
  result.truthMean = summary.at("ground_truth_error").at("mean").get<double>();
  result.truthP90 = summary.at("ground_truth_error").at("p90").get<double>();
}

std::string genusOf(const TriangleMesh& mesh)
{
  const MeshReport report = validateMesh(mesh);
  return report.boundaryLoops == 1 && report.genus == 0 ? "disk" : std::to_string(report.genus);
}

CaseResult runCase(
  const SuiteCase& c, const std::filesystem::path& directory, const BenchmarkOptions& options)
{
  CaseResult result;
  result.name = c.name;
  result.sourceVertices = c.source.vertexCount();
  result.targetVertices = c.target.vertexCount();
  result.genus = genusOf(c.source);
  result.landmarks = static_cast<int>(c.landmarks.landmarks.size());
  result.paths = static_cast<int>(c.landmarks.closedPaths.size());
  try
  {
    measure(writeSuiteCase(c, directory), directory, options, result);
  }
  catch (const Error& error)
  {
    result.failure = error.what();
  }
  catch (const json::exception& error)
  {
    result.failure = std::string("unreadable report: ") + error.what();
  }
  return result;
}

std::string fixed(double value, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string general(double value, int digits)
{
  std::ostringstream out;
  out << std::setprecision(digits) << value;
  return out.str();
}

std::string markdownTable(const std::vector<CaseResult>& results)
{
  std::ostringstream out;
  out << "| case | vertices (source / target) | genus | landmarks (paths) | map s: cut / flatten "
         "/ boundary / cage / refine / extract | evaluate s | flipped | isopoint error (mean) | "
         "ground-truth error (mean / p90) | target met |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseResult& r : results)
  {
    out << "| " << r.name << " | " << r.sourceVertices << " / " << r.targetVertices << " | "
        << r.genus << " | " << r.landmarks << " (" << r.paths << ") | ";
    if (!r.failure.empty())
    {
      out << "failed: " << r.failure << " | | | | | no |\n";
      continue;
    }
    out << fixed(r.mapSeconds, 1) << ": ";
    for (std::size_t s = 0; s < r.seconds.size(); ++s)
    {
      out << (s ? " / " : "") << fixed(r.seconds[s], 1);
    }
    out << " | " << fixed(r.evaluateSeconds, 1) << " | " << r.flipped << " | "
        << general(r.isopointError, 2) << " | " << fixed(r.truthMean, 4) << " / "
        << fixed(r.truthP90, 4) << " | " << (r.meetsTarget() ? "yes" : "no") << " |\n";
  }
  return out.str();
}

std::string csvTable(const std::vector<CaseResult>& results)
{
  std::ostringstream out;
  out << "case,source_vertices,target_vertices,genus,landmarks,paths";
  for (const char* stage : stageColumns)
  {
    out << "," << stage << "_seconds";
  }
  out << ",map_seconds,evaluate_seconds,flipped,isopoint_error_mean,ground_truth_error_mean,"
         "ground_truth_error_p90,target_met,failure\n"
      << std::setprecision(6);
  for (const CaseResult& r : results)
  {
    out << r.name << "," << r.sourceVertices << "," << r.targetVertices << "," << r.genus << ","
        << r.landmarks << "," << r.paths;
    for (const double s : r.seconds)
    {
      out << "," << s;
    }
    out << "," << r.mapSeconds << "," << r.evaluateSeconds << "," << r.flipped << ","
        << r.isopointError << "," << r.truthMean << "," << r.truthP90 << ","
        << (r.meetsTarget() ? 1 : 0) << "," << csvField(r.failure) << "\n";
  }
  return out.str();
}

void writeTable(StagedOutput& output, const std::vector<CaseResult>& results)
{
  const std::string extension = output.destination().extension().string();
  output.writeText("", extension == ".csv" ? csvTable(results) : markdownTable(results));
  output.commit();
}

/// A fresh directory under the system's temporary one.
std::filesystem::path temporaryDirectory()
{
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    const auto path =
      std::filesystem::temp_directory_path() / ("densecorr-benchmark-" + std::to_string(device()));
    if (std::filesystem::create_directory(path))
    {
      return path;
    }
  }
  throw Error("no temporary directory could be made under " +
    std::filesystem::temp_directory_path().string());
}

/// Where the cases go: DIR of --output, staged and kept; or a temporary
/// directory, removed at the end.
class BenchmarkDirectory
{
public:
  explicit BenchmarkDirectory(const CommandLine& line)
  {
    if (line.has("output"))
    {
      staged_ =
        std::make_unique<StagedOutput>(line.value("output", ""), StagedOutput::Kind::Directory);
      path_ = staged_->staging();
    }
    else
    {
      path_ = temporaryDirectory();
    }
  }
  ~BenchmarkDirectory()
  {
    if (!staged_)
    {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
    }
  }
  BenchmarkDirectory(const BenchmarkDirectory&) = delete;
  BenchmarkDirectory& operator=(const BenchmarkDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  void keep()
  {
    if (staged_)
    {
      staged_->commit();
    }
  }

private:
  std::unique_ptr<StagedOutput> staged_;
  std::filesystem::path path_;
};
} // namespace

int runBenchmark(const std::vector<std::string>& args)
{
  const CommandLine line(
    args, {"size", "output", "table", "sample"}, {"refine", "no-automatic-slits", "verbose"});
  if (!line.positional().empty())
  {
    throw UsageError{"unexpected argument '" + line.positional().front() + "'"};
  }
  const BenchmarkOptions options{
    std::to_string(line.integer("sample", 1000, 0, std::numeric_limits<int>::max())),
    line.has("refine"), !line.has("no-automatic-slits"), line.has("verbose")};
  const std::string table = line.value("table", "");
  const std::string extension = std::filesystem::path(table).extension().string();
  if (!table.empty() && extension != ".md" && extension != ".csv")
  {
    throw UsageError{"--table must name a .md or a .csv file, not '" + table + "'"};
  }
  const SuiteSize size = suiteSize(line);
  // Both destinations are checked before the suite runs, not after.
  const auto tableOutput =
    table.empty() ? nullptr : std::make_unique<StagedOutput>(table, StagedOutput::Kind::File);
  BenchmarkDirectory directory(line);
  std::cerr << "generating the suite (" << line.value("size", "small") << ")" << std::endl;
  const auto suite = generateSuite(size);
  std::vector<CaseResult> results;
  for (std::size_t k = 0; k < suite.size(); ++k)
  {
    const SuiteCase& c = suite[k];
    std::cerr << "[" << k + 1 << "/" << suite.size() << "] " << c.name << ": "
              << c.source.vertexCount() << " / " << c.target.vertexCount() << " vertices"
              << std::endl;
    results.push_back(runCase(c, directory.path() / c.name, options));
    const CaseResult& r = results.back();
    std::cerr << "[" << k + 1 << "/" << suite.size() << "] " << c.name << ": "
              << (r.failure.empty() ? "ground-truth error mean " + fixed(r.truthMean, 4) +
                       ", flipped " + std::to_string(r.flipped)
                                    : "failed: " + r.failure)
              << std::endl;
  }
  directory.keep();
  if (tableOutput)
  {
    writeTable(*tableOutput, results);
  }
  std::cout << markdownTable(results);
  const auto failed = std::count_if(
    results.begin(), results.end(), [](const CaseResult& r) { return !r.failure.empty(); });
  return failed ? 1 : 0;
}

} // namespace densecorr::app
