// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the pair of issue 5's end-to-end figure: two ~100k-vertex closed
// meshes of different shape and tessellation (a bumpy sphere and a
// stretched, differently bumped one), with 30 landmarks, 29 of them on one
// closed path. benchmark-map.sh then times `densecorr map` on it.
//
// With --scaling it maps such pairs itself (mapPair, in this process, no
// files), one per size, and prints each stage's wall time and peak memory
// and how each grows with the size: issue 16's table, exponent
// log(t2 / t1) / log(n2 / n1) between consecutive sizes (1: linear).
//
// usage: BenchmarkMapPair DIR [vertices (default 100000)]
//        BenchmarkMapPair --scaling [vertices...] (default 100000 500000 1000000)
#include "SyntheticMeshes.h"
#include "densecorr/Landmarks.h"
#include "densecorr/MapPair.h"
#include "densecorr/Memory.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <vector>

namespace
{
using namespace densecorr;

struct Shape
{
  double stretch[3];
  double bumps;
  int frequency;
};

/// A latitude-longitude sphere of about `vertices` points, stretched and bumped.
TriangleMesh sphere(int vertices, const Shape& shape)
{
  const int around = static_cast<int>(std::sqrt(vertices * 1.6));
  const int rings = std::max(3, vertices / around + 1);
  auto place = [&](double theta, double phi)
  {
    const double r =
      1.0 + shape.bumps * std::sin(shape.frequency * theta) * std::cos(shape.frequency * phi);
    return Eigen::RowVector3d(shape.stretch[0] * r * std::sin(theta) * std::cos(phi),
      shape.stretch[1] * r * std::sin(theta) * std::sin(phi),
      shape.stretch[2] * r * std::cos(theta));
  };
  return densecorr::testing::latitudeLongitudeSphere(around, rings, place);
}

void writeOFF(const TriangleMesh& mesh, const std::string& fileName)
{
  std::ofstream out(fileName);
  out.precision(17);
  out << "OFF\n" << mesh.vertexCount() << " " << mesh.triangleCount() << " 0\n";
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    out << mesh.points(v, 0) << " " << mesh.points(v, 1) << " " << mesh.points(v, 2) << "\n";
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    out << "3 " << mesh.triangles(f, 0) << " " << mesh.triangles(f, 1) << " "
        << mesh.triangles(f, 2) << "\n";
  }
}

/// The location of spherical direction (theta, phi) on a mesh made by sphere().
LandmarkLocation near(const TriangleMesh& mesh, const Shape& shape, double theta, double phi)
{
  const Eigen::RowVector3d direction(shape.stretch[0] * std::sin(theta) * std::cos(phi),
    shape.stretch[1] * std::sin(theta) * std::sin(phi), shape.stretch[2] * std::cos(theta));
  Eigen::Index nearest;
  (mesh.points.rowwise() - direction).rowwise().squaredNorm().minCoeff(&nearest);
  LandmarkLocation location;
  location.kind = LandmarkLocation::Kind::Vertex;
  location.surface.vertex = static_cast<int>(nearest);
  return location;
}

const Shape sourceShape{{1.0, 1.0, 1.0}, 0.05, 5};
const Shape targetShape{{1.3, 0.8, 1.1}, 0.08, 3};

struct Pair
{
  TriangleMesh source;
  TriangleMesh target;
  LandmarkFile landmarks;
};

Landmark landmarkAt(const Pair& pair, const std::string& name, double theta, double phi)
{
  Landmark landmark;
  landmark.name = name;
  landmark.source = near(pair.source, sourceShape, theta, phi);
  landmark.target = near(pair.target, targetShape, theta, phi);
  return landmark;
}

/// The two meshes (the target ~7% finer) and 31 landmarks: 29 on a wavy
/// closed path round the equator, one at each pole.
Pair makePair(int vertices)
{
  Pair pair;
  pair.source = sphere(vertices, sourceShape);
  pair.target = sphere(static_cast<int>(vertices * 1.07), targetShape);
  std::vector<int> path;
  for (int l = 0; l < 29; ++l)
  {
    const double phi = 2 * M_PI * l / 29;
    const double theta = M_PI / 2 + 0.3 * std::sin(3 * phi);
    pair.landmarks.landmarks.push_back(landmarkAt(pair, "loop" + std::to_string(l), theta, phi));
    path.push_back(l);
  }
  pair.landmarks.landmarks.push_back(landmarkAt(pair, "north", 0.0, 0.0));
  pair.landmarks.landmarks.push_back(landmarkAt(pair, "south", M_PI, 0.0));
  pair.landmarks.closedPaths.push_back(path);
  return pair;
}

int writePair(const std::string& directory, int vertices)
{
  const Pair pair = makePair(vertices);
  writeOFF(pair.source, directory + "/source.off");
  writeOFF(pair.target, directory + "/target.off");
  writeLandmarks(pair.landmarks, directory + "/pair.landmarks.json");
  std::printf(
    "wrote %s/source.off (%d vertices), %s/target.off (%d vertices), %s/pair.landmarks.json "
    "(%zu landmarks)\n",
    directory.c_str(), pair.source.vertexCount(), directory.c_str(), pair.target.vertexCount(),
    directory.c_str(), pair.landmarks.landmarks.size());
  return 0;
}

/// The process's peak resident memory (VmHWM) in MB since the last
/// resetPeakMemory().
double peakMemoryMB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      std::istringstream fields(line.substr(6));
      double kB = 0;
      fields >> kB;
      return kB / 1024.0;
    }
  }
  return 0.0;
}

/// Lowers the peak to the current resident memory (Linux: clear_refs 5), so
/// that each stage's peak is its own.
void resetPeakMemory()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}

/// CPU seconds (user and system, all threads) the process has used: on a
/// machine shared with other jobs a steadier measure of work than wall time.
double cpuSeconds()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
    1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

struct Measured
{
  int vertices = 0;
  std::array<double, mapStageCount> seconds{};
  std::array<double, mapStageCount> cpuSeconds{};
  std::array<double, mapStageCount> peakMB{};
  double totalSeconds = 0.0;
  /// What the boundary transfer did, which decides its cost: pairs put on a
  /// common disk, vertices moved by the fold repair.
  int commonDiskPairs = 0;
  int repairedVertices = 0;
};

/// Maps one pair; the stage a progress call belongs to tells when a stage
/// starts, which is when the previous stage's peak is read and reset.
Measured measure(int vertices)
{
  const Pair pair = makePair(vertices);
  Measured measured;
  measured.vertices = pair.source.vertexCount();
  int current = -1;
  double cpuAtStart = cpuSeconds();
  auto stageEnds = [&]()
  {
    const double cpu = cpuSeconds();
    if (current >= 0)
    {
      measured.peakMB[current] = std::max(measured.peakMB[current], peakMemoryMB());
      measured.cpuSeconds[current] += cpu - cpuAtStart;
    }
    cpuAtStart = cpu;
    resetPeakMemory();
  };
  MapOptions options;
  // The spheres hold no protrusion, so no slit is planned and the result is
  // the same; without the planner, whose trial flattening of the source is
  // the source's flattening, that flattening is timed as its own stage
  // rather than within the source's cut.
  options.automaticSlits = false;
  options.progress = [&](double fraction)
  {
    int stage = current < 0 ? 0 : current;
    while (stage + 1 < mapStageCount &&
      fraction >= mapStageStart(static_cast<MapStage>(stage + 1)) - 1e-12)
    {
      ++stage;
    }
    if (stage != current)
    {
      stageEnds();
      current = stage;
    }
  };
  const auto start = std::chrono::steady_clock::now();
  const MapResult result = mapPair(pair.source, pair.target, pair.landmarks, options);
  measured.totalSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stageEnds();
  measured.seconds = result.seconds;
  for (const MappedSide* side : {&result.source, &result.target})
  {
    for (const PartFlattening& part : side->flattening.parts)
    {
      std::fprintf(stderr, "  %s part: %.1f s, %d Newton iterations: %s\n",
        side == &result.source ? "source" : "target", part.flat.seconds, part.flat.iterations,
        part.flat.note.c_str());
    }
  }
  measured.commonDiskPairs = static_cast<int>(result.boundaryTransfer.source.commonDisk.sum());
  measured.repairedVertices = static_cast<int>(
    result.boundaryTransfer.source.repaired.sum() + result.boundaryTransfer.target.repaired.sum());
  return measured;
}

double exponent(double before, double after, int n1, int n2)
{
  return before > 0 && after > 0 ? std::log(after / before) / std::log(double(n2) / n1) : NAN;
}

void printRow(const char* name, const std::vector<Measured>& runs,
  const std::function<double(const Measured&)>& seconds,
  const std::function<double(const Measured&)>& peak)
{
  std::printf("%-26s", name);
  for (const auto& run : runs)
  {
    std::printf(" %8.2f s %6.0f MB", seconds(run), peak(run));
  }
  for (std::size_t r = 1; r < runs.size(); ++r)
  {
    std::printf(" %6.2f",
      exponent(seconds(runs[r - 1]), seconds(runs[r]), runs[r - 1].vertices, runs[r].vertices));
  }
  std::printf("\n");
}

/// One table: wall (or CPU) seconds and peak memory per stage and size.
void printTable(const std::vector<Measured>& runs, const char* title,
  std::array<double, mapStageCount> Measured::*seconds,
  const std::function<double(const Measured&)>& total)
{
  std::printf("%-26s", title);
  for (const auto& run : runs)
  {
    std::printf(" %9d vertices", run.vertices);
  }
  std::printf("  exponents\n");
  for (int s = 0; s < mapStageCount; ++s)
  {
    if (s == static_cast<int>(MapStage::MapRefinement))
    {
      continue;
    }
    printRow(
      mapStageName(static_cast<MapStage>(s)), runs,
      [s, seconds](const Measured& m) { return (m.*seconds)[s]; },
      [s](const Measured& m) { return m.peakMB[s]; });
  }
  printRow("all (mapPair)", runs, total,
    [](const Measured& m) { return *std::max_element(m.peakMB.begin(), m.peakMB.end()); });
}

int scaling(const std::vector<int>& sizes)
{
  std::vector<Measured> runs;
  for (int vertices : sizes)
  {
    runs.push_back(measure(vertices));
    std::fprintf(stderr,
      "mapped %d vertices in %.1f s (boundary transfer: %d pairs on a common disk, %d vertices "
      "repaired)\n",
      runs.back().vertices, runs.back().totalSeconds, runs.back().commonDiskPairs,
      runs.back().repairedVertices);
  }
  std::fflush(stderr);
  printTable(runs, "wall time, peak memory", &Measured::seconds,
    [](const Measured& m) { return m.totalSeconds; });
  printTable(runs, "CPU time, peak memory", &Measured::cpuSeconds,
    [](const Measured& m)
    { return std::accumulate(m.cpuSeconds.begin(), m.cpuSeconds.end(), 0.0); });
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(
      stderr, "usage: %s DIR [vertices]\n       %s --scaling [vertices...]\n", argv[0], argv[0]);
    return 2;
  }
  if (std::string(argv[1]) == "--scaling")
  {
    densecorr::keepFreedMemoryForReuse(); // as the densecorr command does
    std::vector<int> sizes;
    for (int a = 2; a < argc; ++a)
    {
      sizes.push_back(std::atoi(argv[a]));
    }
    return scaling(sizes.empty() ? std::vector<int>{100000, 500000, 1000000} : sizes);
  }
  return writePair(argv[1], argc > 2 ? std::atoi(argv[2]) : 100000);
}
