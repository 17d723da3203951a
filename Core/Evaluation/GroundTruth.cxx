// SPDX-License-Identifier: GPL-3.0-or-later
#include "densecorr/GroundTruth.h"

#include "densecorr/FileWriting.h"
#include "densecorr/GeodesicDistance.h"
#include "densecorr/Geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>

namespace densecorr
{

namespace
{
constexpr const char* header = "target_cell,b0,b1,b2";

std::string trimmed(const std::string& text)
{
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos)
  {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> fields(const std::string& line)
{
  std::vector<std::string> result;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ','))
  {
    result.push_back(trimmed(field));
  }
  if (!line.empty() && line.back() == ',')
  {
    result.emplace_back();
  }
  return result;
}

/// Parses the whole field as a number of type T, or fails.
template <typename T>
bool parseNumber(const std::string& field, T& value)
{
  std::istringstream in(field);
  in >> value;
  return !field.empty() && in && in.peek() == std::char_traits<char>::eof();
}

SurfacePoint parseRow(const std::string& line, const std::string& where, const TriangleMesh& target)
{
  const auto values = fields(line);
  if (values.size() != 4)
  {
    throw Error(
      where + ": expected 4 fields (" + header + "), found " + std::to_string(values.size()));
  }
  SurfacePoint p;
  long long cell = 0;
  if (!parseNumber(values[0], cell))
  {
    throw Error(where + ": target_cell '" + values[0] + "' is not an integer");
  }
  for (int k = 0; k < 3; ++k)
  {
    if (!parseNumber(values[k + 1], p.barycentric[k]) || !std::isfinite(p.barycentric[k]))
    {
      throw Error(where + ": b" + std::to_string(k) + " '" + values[k + 1] + "' is not a number");
    }
  }
  if (cell == -1 && p.barycentric.isZero(0.0))
  {
    p.barycentric.setZero();
    return p;
  }
  if (cell < 0 || cell >= target.triangleCount())
  {
    throw Error(where + ": target_cell " + values[0] + " is not a triangle of the target (0 to " +
      std::to_string(target.triangleCount() - 1) + "; -1 with zero weights for no ground truth)");
  }
  p.triangle = static_cast<int>(cell);
  if (p.barycentric.minCoeff() < 0.0 || p.barycentric.maxCoeff() > 1.0)
  {
    throw Error(where + ": weights must each be in [0, 1]");
  }
  if (std::abs(p.barycentric.sum() - 1.0) > 1e-6)
  {
    std::ostringstream sum;
    sum << std::setprecision(9) << p.barycentric.sum();
    throw Error(where + ": weights sum to " + sum.str() + ", not 1 (within 1e-6)");
  }
  p.barycentric /= p.barycentric.sum();
  return p;
}

/// The vertices to measure: all with ground truth, or a reproducible sample.
/// Fisher-Yates on raw std::mt19937 output (fixed by the standard), unlike
/// std::shuffle and the distributions, whose results vary between libraries.
std::vector<int> sampleVertices(const GroundTruth& truth, const GroundTruthOptions& options)
{
  std::vector<int> candidates;
  for (std::size_t v = 0; v < truth.truth.size(); ++v)
  {
    if (truth.truth[v].triangle >= 0)
    {
      candidates.push_back(static_cast<int>(v));
    }
  }
  const auto n = candidates.size();
  if (options.sampleSize <= 0 || n <= static_cast<std::size_t>(options.sampleSize))
  {
    return candidates;
  }
  std::mt19937 random(options.seed);
  const auto size = static_cast<std::size_t>(options.sampleSize);
  for (std::size_t i = 0; i < size; ++i)
  {
    const std::size_t j = i + random() % (n - i);
    std::swap(candidates[i], candidates[j]);
  }
  candidates.resize(size);
  std::sort(candidates.begin(), candidates.end());
  return candidates;
}
} // namespace

double surfaceArea(const TriangleMesh& mesh)
{
  return surfaceArea(mesh.points, mesh.triangles);
}

GroundTruth parseGroundTruth(const std::string& text, const std::string& fileName,
  int sourceVertices, const TriangleMesh& target)
{
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || trimmed(line) != header)
  {
    throw Error(fileName + ":1: expected the header '" + header + "'");
  }
  GroundTruth result;
  int lineNumber = 1;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (trimmed(line).empty())
    {
      continue;
    }
    result.truth.push_back(parseRow(line, fileName + ":" + std::to_string(lineNumber), target));
  }
  if (static_cast<int>(result.truth.size()) != sourceVertices)
  {
    throw Error(fileName + ": has " + std::to_string(result.truth.size()) +
      " rows, expected one per source vertex (" + std::to_string(sourceVertices) + ")");
  }
  return result;
}

GroundTruth readGroundTruth(
  const std::string& fileName, int sourceVertices, const TriangleMesh& target)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    throw Error(fileName + ": cannot open the ground-truth file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseGroundTruth(text.str(), fileName, sourceVertices, target);
}

void writeGroundTruth(
  const GroundTruth& truth, const TriangleMesh& target, const std::string& fileName)
{
  std::ostringstream out;
  out << header << "\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const SurfacePoint& p : truth.truth)
  {
    if (p.triangle < 0 || p.triangle >= target.triangleCount())
    {
      out << "-1,0,0,0\n";
      continue;
    }
    out << p.triangle << "," << p.barycentric[0] << "," << p.barycentric[1] << ","
        << p.barycentric[2] << "\n";
  }
  writeWholeFile(fileName, out.str(), fileName);
}

GroundTruthEvaluation evaluateGroundTruth(const TriangleMesh& target,
  const std::vector<SurfacePoint>& mapped, const GroundTruth& truth,
  const GroundTruthOptions& options)
{
  if (mapped.size() != truth.truth.size())
  {
    throw Error("ground truth: " + std::to_string(truth.truth.size()) + " ground-truth rows for " +
      std::to_string(mapped.size()) + " mapped source vertices");
  }
  GroundTruthEvaluation result;
  result.targetArea = surfaceArea(target);
  result.sample = sampleVertices(truth, options);
  const SurfaceGeodesics geodesics(target);
  const double scale = 1.0 / std::sqrt(result.targetArea);
  result.errors.resize(static_cast<Eigen::Index>(result.sample.size()));
  for (std::size_t i = 0; i < result.sample.size(); ++i)
  {
    const int v = result.sample[i];
    if (mapped[v].triangle < 0)
    {
      throw Error("ground truth: source vertex " + std::to_string(v) +
        " has ground truth but no image on the target");
    }
    result.errors[static_cast<Eigen::Index>(i)] =
      geodesics.exactDistance(truth.truth[v], mapped[v]) * scale;
  }
  result.statistics = summarizeErrors(result.errors);
  return result;
}

} // namespace densecorr
