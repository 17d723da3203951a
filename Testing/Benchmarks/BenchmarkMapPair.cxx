// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the pair of issue 5's end-to-end figure: two ~100k-vertex closed
// meshes of different shape and tessellation (a bumpy sphere and a
// stretched, differently bumped one), with 30 landmarks, 29 of them on one
// closed path. benchmark-map.sh then times `densecorr map` on it.
//
// usage: BenchmarkMapPair DIR [vertices (default 100000)]
#include "SyntheticMeshes.h"
#include "densecorr/Landmarks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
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
} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DIR [vertices]\n", argv[0]);
    return 2;
  }
  const std::string directory = argv[1];
  const int vertices = argc > 2 ? std::atoi(argv[2]) : 100000;
  const Shape sourceShape{{1.0, 1.0, 1.0}, 0.05, 5};
  const Shape targetShape{{1.3, 0.8, 1.1}, 0.08, 3};
  const TriangleMesh source = sphere(vertices, sourceShape);
  const TriangleMesh target = sphere(static_cast<int>(vertices * 1.07), targetShape);
  writeOFF(source, directory + "/source.off");
  writeOFF(target, directory + "/target.off");

  LandmarkFile file;
  std::vector<int> path;
  for (int l = 0; l < 29; ++l)
  {
    const double phi = 2 * M_PI * l / 29;
    const double theta = M_PI / 2 + 0.3 * std::sin(3 * phi);
    Landmark landmark;
    landmark.name = "loop" + std::to_string(l);
    landmark.source = near(source, sourceShape, theta, phi);
    landmark.target = near(target, targetShape, theta, phi);
    file.landmarks.push_back(landmark);
    path.push_back(l);
  }
  Landmark pole;
  pole.name = "north";
  pole.source = near(source, sourceShape, 0.0, 0.0);
  pole.target = near(target, targetShape, 0.0, 0.0);
  file.landmarks.push_back(pole);
  Landmark other;
  other.name = "south";
  other.source = near(source, sourceShape, M_PI, 0.0);
  other.target = near(target, targetShape, M_PI, 0.0);
  file.landmarks.push_back(other);
  file.closedPaths.push_back(path);
  writeLandmarks(file, directory + "/pair.landmarks.json");
  std::printf(
    "wrote %s/source.off (%d vertices), %s/target.off (%d vertices), %s/pair.landmarks.json "
    "(%zu landmarks)\n",
    directory.c_str(), source.vertexCount(), directory.c_str(), target.vertexCount(),
    directory.c_str(), file.landmarks.size());
  return 0;
}
