// SPDX-License-Identifier: GPL-3.0-or-later
// The path cutter's geodesics: 25 landmarks on one closed path round a bumpy
// ellipsoid of ~100k faces (argument 0: smooth, 1: rough like a scan), joined
// by 25 segments, finder construction included. Before the timings, a table
// of Smooth's length excess over CGAL's exact geodesics on 8k-face versions
// of the same surfaces (exact geodesics take minutes on 100k faces).
#include "densecorr/GeodesicPath.h"
#include "densecorr/Geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

namespace
{

using densecorr::GeodesicMethod;
using densecorr::GeodesicPathFinder;
using densecorr::GeodesicPathOptions;
using densecorr::HalfedgeTopology;
using densecorr::TriangleMesh;

using densecorr::pi;
constexpr int kLandmarks = 25;

/// A bumpy ellipsoid: each face of an icosahedron split into frequency^2
/// triangles (20 f^2 faces, 10 f^2 + 2 vertices), pushed onto the unit
/// sphere, then scaled. `noise` moves each vertex along its radius by up to
/// that fraction of an edge, at random, like a scan's roughness (which makes
/// many saddle vertices). `directions` gets the unit-sphere position of each
/// vertex, to place landmarks independently of the resolution.
TriangleMesh bumpyEllipsoid(int frequency, double noise, densecorr::Points& directions)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  const std::array<Eigen::Vector3d, 12> corners{
    {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
      {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}}};
  const std::array<std::array<int, 3>, 20> faces{{{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10},
    {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2},
    {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}}};
  // A lattice point shared by faces is keyed by its integer weights on the
  // icosahedron's corners, so that each face finds the same vertex.
  std::map<std::array<int, 6>, int> index;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> triangles;
  const auto vertex = [&](const std::array<int, 3>& face, int i, int j)
  {
    std::array<std::pair<int, int>, 3> weights{
      {{face[0], frequency - i - j}, {face[1], i}, {face[2], j}}};
    std::sort(weights.begin(), weights.end());
    std::array<int, 6> key{};
    int slot = 0;
    for (const auto& [corner, weight] : weights)
    {
      if (weight > 0)
      {
        key[slot++] = corner;
        key[slot++] = weight;
      }
    }
    const auto [it, added] = index.emplace(key, static_cast<int>(points.size()));
    if (added)
    {
      points.push_back(
        ((frequency - i - j) * corners[face[0]] + i * corners[face[1]] + j * corners[face[2]])
          .normalized());
    }
    return it->second;
  };
  for (const auto& face : faces)
  {
    for (int i = 0; i < frequency; ++i)
    {
      for (int j = 0; i + j < frequency; ++j)
      {
        triangles.emplace_back(vertex(face, i, j), vertex(face, i + 1, j), vertex(face, i, j + 1));
        if (i + j + 1 < frequency)
        {
          triangles.emplace_back(
            vertex(face, i + 1, j), vertex(face, i + 1, j + 1), vertex(face, i, j + 1));
        }
      }
    }
  }
  TriangleMesh mesh;
  mesh.points.resize(static_cast<int>(points.size()), 3);
  directions.resize(mesh.points.rows(), 3);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> roughness(-noise / frequency, noise / frequency);
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    const Eigen::Vector3d& d = points[v];
    const double bump = 1.0 +
      0.08 * std::sin(5 * d.x()) * std::sin(4 * d.y()) * std::sin(3 * d.z()) + roughness(random);
    directions.row(v) = d.transpose();
    mesh.points.row(v) = (bump * d).cwiseProduct(Eigen::Vector3d(1.5, 1.0, 0.7)).transpose();
  }
  mesh.triangles.resize(static_cast<int>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    mesh.triangles.row(f) = triangles[f].transpose();
  }
  return mesh;
}

/// The vertices nearest to kLandmarks directions on a closed, wavy loop.
std::vector<int> landmarks(const densecorr::Points& directions)
{
  std::vector<int> result;
  for (int k = 0; k < kLandmarks; ++k)
  {
    const double angle = 2.0 * pi * k / kLandmarks;
    const Eigen::Vector3d d =
      Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.4 * std::sin(3 * angle)).normalized();
    Eigen::Index best = 0;
    (directions * d).maxCoeff(&best);
    result.push_back(static_cast<int>(best));
  }
  return result;
}

struct Surface
{
  TriangleMesh mesh;
  HalfedgeTopology topology;
  std::vector<int> landmarks;

  Surface(int frequency, double noise)
  {
    densecorr::Points directions;
    mesh = bumpyEllipsoid(frequency, noise, directions);
    topology = HalfedgeTopology(mesh.triangles, mesh.vertexCount());
    landmarks = ::landmarks(directions);
  }
};

constexpr double kScanNoise = 0.2;

/// 100,820 faces, 50,412 vertices; smooth or rough.
const Surface& largeSurface(bool rough)
{
  static const Surface smooth(71, 0.0);
  static const Surface scan(71, kScanNoise);
  return rough ? scan : smooth;
}

/// Times joining the landmarks of the closed path, building the finder
/// first; state.range(0): 1 for the rough surface. Counters: the time of the
/// 25 queries alone, their worst, the total length and straightening passes.
void benchmarkPath(benchmark::State& state, GeodesicMethod method, GeodesicPathOptions options)
{
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const Surface& s = largeSurface(state.range(0) != 0);
  double length = 0.0;
  double queries = 0.0;
  double slowest = 0.0;
  int passes = 0;
  for (auto _ : state)
  {
    const GeodesicPathFinder finder(s.mesh, s.topology, options);
    length = 0.0;
    passes = 0;
    for (int k = 0; k < kLandmarks; ++k)
    {
      const auto start = Clock::now();
      const auto path = finder.find(s.landmarks[k], s.landmarks[(k + 1) % kLandmarks], method);
      const double elapsed = seconds(Clock::now() - start);
      queries += elapsed;
      slowest = std::max(slowest, elapsed);
      length += path.length;
      passes = std::max(passes, path.iterations);
    }
    benchmark::DoNotOptimize(length);
  }
  state.counters["queries_ms"] = 1e3 * queries / state.iterations();
  state.counters["slowest_ms"] = 1e3 * slowest;
  state.counters["length"] = length;
  state.counters["maxPasses"] = passes;
}

void BM_Construction(benchmark::State& state)
{
  const Surface& s = largeSurface(false);
  for (auto _ : state)
  {
    const GeodesicPathFinder finder(s.mesh, s.topology);
    benchmark::DoNotOptimize(&finder);
  }
}

GeodesicPathOptions withSteinerPoints(int k)
{
  GeodesicPathOptions options;
  options.steinerPoints = k;
  return options;
}

GeodesicPathOptions withDijkstra()
{
  GeodesicPathOptions options;
  options.search = GeodesicPathOptions::Search::Dijkstra;
  return options;
}

using ExactKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
using ShortestPaths =
  CGAL::Surface_mesh_shortest_path<CGAL::Surface_mesh_shortest_path_traits<ExactKernel, CgalMesh>>;

CgalMesh toCgal(const TriangleMesh& mesh)
{
  CgalMesh cgal;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    cgal.add_vertex(ExactKernel::Point_3(mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2)));
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    cgal.add_face(CgalMesh::Vertex_index(mesh.triangles(f, 0)),
      CgalMesh::Vertex_index(mesh.triangles(f, 1)), CgalMesh::Vertex_index(mesh.triangles(f, 2)));
  }
  return cgal;
}

/// The landmark segments of `s`, then 5 random pairs from each of `sources`
/// random vertices, grouped by source.
std::vector<std::pair<int, int>> samplePairs(const Surface& s, int sources)
{
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < kLandmarks; ++k)
  {
    pairs.emplace_back(s.landmarks[k], s.landmarks[(k + 1) % kLandmarks]);
  }
  std::mt19937 random(11);
  std::uniform_int_distribution<int> vertex(0, s.mesh.vertexCount() - 1);
  for (int i = 0; i < sources; ++i)
  {
    const int source = vertex(random);
    for (int j = 0; j < 5; ++j)
    {
      pairs.emplace_back(source, vertex(random));
    }
  }
  return pairs;
}

/// CGAL's exact distance for each pair; one sequence tree per run of pairs
/// from the same source.
std::vector<double> exactDistances(
  const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& pairs, double& seconds)
{
  const CgalMesh cgal = toCgal(mesh);
  std::vector<double> distances;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < pairs.size();)
  {
    ShortestPaths paths(cgal);
    paths.add_source_point(CgalMesh::Vertex_index(pairs[i].first));
    paths.build_sequence_tree();
    for (const int source = pairs[i].first; i < pairs.size() && pairs[i].first == source; ++i)
    {
      distances.push_back(
        paths.shortest_distance_to_source_points(CgalMesh::Vertex_index(pairs[i].second)).first);
    }
  }
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return distances;
}

/// Mean and max of `length(pair) / exact - 1` over the pairs.
template <typename Length>
std::pair<double, double> excess(
  const std::vector<std::pair<int, int>>& pairs, const std::vector<double>& exact, Length length)
{
  double sum = 0.0;
  double max = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i)
  {
    if (exact[i] > 0.0)
    {
      const double e = length(pairs[i].first, pairs[i].second) / exact[i] - 1.0;
      sum += e;
      max = std::max(max, e);
      ++count;
    }
  }
  return {sum / count, max};
}

/// Smooth's (and the edge path's) length excess over the exact geodesics on
/// the surface at `frequency`, for each number of Steiner points.
void reportAccuracy(int frequency, double noise, int randomSources)
{
  const Surface s(frequency, noise);
  const auto pairs = samplePairs(s, randomSources);
  double exactSeconds = 0.0;
  const std::vector<double> exact = exactDistances(s.mesh, pairs, exactSeconds);
  const GeodesicPathFinder edges(s.mesh, s.topology);
  const auto [edgeMean, edgeMax] = excess(pairs, exact,
    [&](int a, int b) { return edges.find(a, b, GeodesicMethod::EdgeDijkstra).length; });
  std::printf("%d faces, noise %.1f, %zu pairs, exact in %.1f s; EdgeDijkstra: mean %.2f%%, "
              "max %.2f%%\n",
    s.mesh.triangleCount(), noise, pairs.size(), exactSeconds, 100.0 * edgeMean, 100.0 * edgeMax);
  for (const int k : {0, 1, 2, 3, 4})
  {
    const GeodesicPathFinder finder(s.mesh, s.topology, withSteinerPoints(k));
    const auto [mean, max] =
      excess(pairs, exact, [&](int a, int b) { return finder.find(a, b).length; });
    std::printf(
      "  Smooth, %d Steiner points: mean %.4f%%, max %.4f%%\n", k, 100.0 * mean, 100.0 * max);
  }
}

} // namespace

BENCHMARK(BM_Construction)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(benchmarkPath, Smooth25, GeodesicMethod::Smooth, GeodesicPathOptions{})
  ->Arg(0)
  ->Arg(1)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(benchmarkPath, Smooth25FromEdgePath, GeodesicMethod::Smooth, withSteinerPoints(0))
  ->Arg(0)
  ->Arg(1)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
  benchmarkPath, EdgeDijkstra25AStar, GeodesicMethod::EdgeDijkstra, GeodesicPathOptions{})
  ->Arg(0)
  ->Arg(1)
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
  benchmarkPath, EdgeDijkstra25Dijkstra, GeodesicMethod::EdgeDijkstra, withDijkstra())
  ->Arg(0)
  ->Arg(1)
  ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  std::printf("Smooth's length excess over CGAL's exact geodesics (the landmark segments,\n"
              "then 5 random pairs from each of 5 random sources)\n");
  for (const double noise : {0.0, kScanNoise})
  {
    reportAccuracy(20, noise, 5);
  }
  std::fflush(stdout);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
