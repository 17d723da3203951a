// SPDX-License-Identifier: GPL-3.0-or-later
// ABF++ (densecorr::flattenABF, with its reconstruction) against CGAL's LSCM
// on a bumpy 70-degree spherical cap gridded into 51,200 and 204,800
// triangles. Each flattening runs in a child process of its own so that its
// peak memory (ru_maxrss) is its alone.
//
//   BenchmarkABF                    both sizes, table on stdout
//   BenchmarkABF <cells>            one size: a grid of cells x cells squares
//   BenchmarkABF <cells> abf|cgal   one size, one method, in this process
//                                   (for a profiler)
#include "densecorr/ABF.h"
#include "densecorr/Distortion.h"
#include "densecorr/Geometry.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using densecorr::pi;

/// A 70-degree spherical cap with Gaussian bumps. The square grid is mapped
/// onto the disk by Shirley and Chiu's concentric map, whose creases run
/// along the square's diagonals; splitting each quadrant's squares along the
/// diagonal parallel to those creases keeps every triangle well shaped, the
/// four corners included.
densecorr::TriangleMesh bumpyCap(int cells)
{
  const int side = cells + 1;
  densecorr::TriangleMesh mesh;
  mesh.points.resize(side * side, 3);
  const std::array<std::array<double, 3>, 7> bumps{
    {{0.0, 0.0, 0.08}, {0.5, 0.3, -0.06}, {-0.4, 0.5, 0.07}, {-0.5, -0.4, 0.05},
      {0.35, -0.55, -0.07}, {0.8, 0.0, 0.04}, {0.0, -0.85, 0.05}}};
  for (int j = 0; j < side; ++j)
  {
    for (int i = 0; i < side; ++i)
    {
      const double a = -1.0 + 2.0 * i / cells;
      const double b = -1.0 + 2.0 * j / cells;
      double r = 0.0;
      double phi = 0.0;
      if (std::abs(a) > std::abs(b))
      {
        r = a;
        phi = pi / 4.0 * (b / a);
      }
      else if (b != 0.0)
      {
        r = b;
        phi = pi / 2.0 - pi / 4.0 * (a / b);
      }
      const double x = r * std::cos(phi);
      const double y = r * std::sin(phi);
      double radius = 1.0;
      for (const auto& bump : bumps)
      {
        const double d2 = (x - bump[0]) * (x - bump[0]) + (y - bump[1]) * (y - bump[1]);
        radius += bump[2] * std::exp(-d2 / 0.04);
      }
      const double theta = std::hypot(x, y) * 70.0 * pi / 180.0;
      const double azimuth = std::atan2(y, x);
      mesh.points.row(j * side + i) << radius * std::sin(theta) * std::cos(azimuth),
        radius * std::sin(theta) * std::sin(azimuth), radius * std::cos(theta);
    }
  }
  mesh.triangles.resize(2 * cells * cells, 3);
  int f = 0;
  for (int j = 0; j < cells; ++j)
  {
    for (int i = 0; i < cells; ++i)
    {
      const int v00 = j * side + i;
      const int v10 = v00 + 1;
      const int v01 = v00 + side;
      const int v11 = v01 + 1;
      const bool alongMainDiagonal = (2 * i + 1 - cells) * (2 * j + 1 - cells) > 0;
      if (alongMainDiagonal)
      {
        mesh.triangles.row(f++) << v00, v10, v11;
        mesh.triangles.row(f++) << v00, v11, v01;
      }
      else
      {
        mesh.triangles.row(f++) << v00, v10, v01;
        mesh.triangles.row(f++) << v10, v11, v01;
      }
    }
  }
  return mesh;
}

struct Run
{
  double seconds = 0.0;
  int iterations = 0;
  double secondsPerIteration = 0.0;
  double stretchL2 = 0.0;
  double stretchLinf = 0.0;
  double angleErrorMean = 0.0;
  int flipped = 0;
  int usedABF = 0;
  long peakKiB = 0;
};

Run runABF(const densecorr::TriangleMesh& mesh)
{
  const densecorr::FlattenResult result = densecorr::flattenABF(mesh.points, mesh.triangles);
  const auto distortion = densecorr::measureDistortion(mesh.points, mesh.triangles, result.uv);
  if (result.method != densecorr::FlattenMethod::ABF)
  {
    std::fprintf(stderr, "ABF++: %s\n", result.note.c_str());
  }
  return {result.seconds, result.iterations, result.secondsPerIteration, distortion.stretchL2,
    distortion.stretchLinf, distortion.angleErrorMean, distortion.flippedCount,
    result.method == densecorr::FlattenMethod::ABF, 0};
}

Run runCGAL(const densecorr::TriangleMesh& mesh)
{
  using Kernel = CGAL::Simple_cartesian<double>;
  using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Vertex = SurfaceMesh::Vertex_index;
  namespace SMP = CGAL::Surface_mesh_parameterization;
  SurfaceMesh surface;
  std::vector<Vertex> vertices;
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    vertices.push_back(
      surface.add_vertex(Kernel::Point_3(mesh.points(v, 0), mesh.points(v, 1), mesh.points(v, 2))));
  }
  for (int f = 0; f < mesh.triangleCount(); ++f)
  {
    surface.add_face(vertices[mesh.triangles(f, 0)], vertices[mesh.triangles(f, 1)],
      vertices[mesh.triangles(f, 2)]);
  }
  const auto start = std::chrono::steady_clock::now();
  const auto border = CGAL::Polygon_mesh_processing::longest_border(surface).first;
  auto uvMap = surface.add_property_map<Vertex, Kernel::Point_2>("v:uv").first;
  const auto status =
    SMP::parameterize(surface, SMP::LSCM_parameterizer_3<SurfaceMesh>(), border, uvMap);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (status != SMP::OK)
  {
    std::fprintf(stderr, "CGAL LSCM: %s\n", SMP::get_error_message(status));
  }
  densecorr::Points2 uv(mesh.vertexCount(), 2);
  for (int v = 0; v < mesh.vertexCount(); ++v)
  {
    uv.row(v) << uvMap[vertices[v]].x(), uvMap[vertices[v]].y();
  }
  const auto distortion = densecorr::measureDistortion(mesh.points, mesh.triangles, uv);
  return {seconds, 1, seconds, distortion.stretchL2, distortion.stretchLinf,
    distortion.angleErrorMean, distortion.flippedCount, 0, 0};
}

/// Runs one flattening in a child process and reads back its figures.
Run inChild(int cells, bool abf)
{
  int channel[2];
  if (pipe(channel) != 0)
  {
    std::perror("pipe");
    std::exit(1);
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(channel[0]);
    const auto mesh = bumpyCap(cells);
    const Run run = abf ? runABF(mesh) : runCGAL(mesh);
    const bool written = write(channel[1], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
    _exit(written ? 0 : 1);
  }
  close(channel[1]);
  Run run;
  const bool read_ = read(channel[0], &run, sizeof run) == static_cast<ssize_t>(sizeof run);
  close(channel[0]);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  if (!read_ || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::fprintf(stderr, "the child flattening %d x %d cells failed\n", cells, cells);
    std::exit(1);
  }
  run.peakKiB = usage.ru_maxrss;
  return run;
}

void printRow(const char* name, int faces, const Run& run)
{
  std::printf("%-9s %8d %9.3f %6d %10.4f %9.5f %9.4f %10.5f %7d %8.1f\n", name, faces, run.seconds,
    run.iterations, run.secondsPerIteration, run.stretchL2, run.stretchLinf, run.angleErrorMean,
    run.flipped, run.peakKiB / 1024.0);
}
} // namespace

int main(int argc, char** argv)
{
  std::vector<int> sizes{160, 320};
  if (argc > 1)
  {
    sizes = {std::atoi(argv[1])};
  }
  if (argc > 2)
  {
    const auto mesh = bumpyCap(sizes[0]);
    const bool abf = std::string(argv[2]) == "abf";
    Run run = abf ? runABF(mesh) : runCGAL(mesh);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    run.peakKiB = usage.ru_maxrss;
    printRow(abf ? "ABF++" : "CGAL LSCM", mesh.triangleCount(), run);
    return 0;
  }
  std::printf("%-9s %8s %9s %6s %10s %9s %9s %10s %7s %8s\n", "method", "faces", "time s", "iters",
    "s/iter", "L2", "Linf", "angle err", "flipped", "peak MB");
  std::vector<double> abfTimes;
  for (const int cells : sizes)
  {
    const int faces = 2 * cells * cells;
    const Run abf = inChild(cells, true);
    const Run cgal = inChild(cells, false);
    printRow(abf.usedABF ? "ABF++" : "ABF->LSCM", faces, abf);
    printRow("CGAL LSCM", faces, cgal);
    std::printf(
      "%-9s %8d time ABF++ / CGAL LSCM = %.2f\n", "ratio", faces, abf.seconds / cgal.seconds);
    abfTimes.push_back(abf.seconds);
  }
  if (abfTimes.size() == 2)
  {
    std::printf("ABF++ time growth %d -> %d faces: %.2fx\n", 2 * sizes[0] * sizes[0],
      2 * sizes[1] * sizes[1], abfTimes[1] / abfTimes[0]);
  }
  return 0;
}
