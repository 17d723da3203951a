// SPDX-License-Identifier: GPL-3.0-or-later
// Issue figure: cutting a ~100k-face closed mesh along one closed path of 25
// landmarks, smooth geodesics included, should take under 1 s.
//
// usage: BenchmarkPathCutter [faces (default 100000)] [repeats (default 5)]
#include "SyntheticMeshes.h"
#include "densecorr/PathCutter.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace
{
using namespace densecorr;

/// A latitude-longitude sphere with smooth bumps, about `faces` triangles.
TriangleMesh bumpySphere(int faces)
{
  const int around = static_cast<int>(std::sqrt(faces / 1.6));
  const int rings = std::max(3, faces / (2 * around));
  auto place = [](double theta, double phi)
  {
    const double r = 1.0 + 0.05 * std::sin(5 * theta) * std::cos(7 * phi);
    return Eigen::RowVector3d(r * std::sin(theta) * std::cos(phi),
      r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
  };
  return densecorr::testing::latitudeLongitudeSphere(around, rings, place);
}

/// 25 landmarks on a wavy loop around the sphere, at the nearest vertices,
/// plus one interior landmark at each pole so the halves differ.
CutInput wavyLoop(const TriangleMesh& mesh, int landmarks)
{
  CutInput input;
  std::vector<int> path;
  for (int l = 0; l < landmarks; ++l)
  {
    const double phi = 2 * M_PI * l / landmarks;
    const double theta = M_PI / 2 + 0.3 * std::sin(3 * phi);
    const Eigen::RowVector3d target(
      std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    Eigen::Index nearest;
    (mesh.points.rowwise() - target).rowwise().squaredNorm().minCoeff(&nearest);
    SurfacePoint p;
    p.vertex = static_cast<int>(nearest);
    input.landmarks.push_back(p);
    input.names.push_back("L" + std::to_string(l));
    path.push_back(l);
  }
  for (const int pole : {0, 1})
  {
    SurfacePoint p;
    p.vertex = pole;
    input.landmarks.push_back(p);
    input.names.push_back(pole == 0 ? "north" : "south");
  }
  input.closedPaths.push_back(path);
  return input;
}

double secondsToCut(const TriangleMesh& mesh, const CutInput& input, GeodesicMethod method,
  int repeats, CutResult& result)
{
  double best = 1e30;
  for (int r = 0; r < repeats; ++r)
  {
    CutOptions options;
    options.method = method;
    const auto start = std::chrono::steady_clock::now();
    result = cutAlongPaths(mesh, input, options, "benchmark");
    best = std::min(
      best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}
} // namespace

int main(int argc, char* argv[])
{
  const int faces = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
  const TriangleMesh mesh = bumpySphere(faces);
  const CutInput input = wavyLoop(mesh, 25);
  std::printf("mesh: %d vertices, %d faces; 25 landmarks on one closed path; best of %d\n",
    mesh.vertexCount(), mesh.triangleCount(), repeats);
  std::printf(
    "%-14s %10s %12s %10s %8s\n", "geodesics", "time (s)", "path length", "points", "parts");
  for (const auto method : {GeodesicMethod::Smooth, GeodesicMethod::EdgeDijkstra})
  {
    CutResult cut;
    const double seconds = secondsToCut(mesh, input, method, repeats, cut);
    double length = 0.0;
    for (const auto& segment : cut.segments)
    {
      length += segment.length;
    }
    std::printf("%-14s %10.3f %12.4f %10d %8zu\n",
      method == GeodesicMethod::Smooth ? "smooth" : "edge Dijkstra", seconds, length,
      cut.mesh.vertexCount(), cut.parts.size());
  }
  return 0;
}
