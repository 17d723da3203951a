// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 11's figure: reading a landmark file is linear in its landmarks
// (100k landmarks took 27 s only to be rejected). Parses files of N
// landmarks with one closed path through all of them, and a file whose last
// landmark repeats a name, and prints the time per landmark for each N: a
// linear parser keeps it flat.
//
// Issue 12's figure: placing point landmarks (x, y, z) on a mesh of 500k
// triangles, for a few up to many landmarks: the time per landmark of the
// closest-point search resolveLandmarks() makes.
//
// usage: BenchmarkLandmarks [largest N (default 200000)]
#include "SyntheticMeshes.h"
#include "densecorr/Geometry.h"
#include "densecorr/Landmarks.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace
{
std::string landmarkFile(int count, bool repeatLastName)
{
  std::string list, path;
  for (int i = 0; i < count; ++i)
  {
    const std::string name = "l" + std::to_string(repeatLastName && i == count - 1 ? 0 : i);
    list += std::string(i ? "," : "") + "{\"name\": \"" + name +
      "\", \"source\": {\"vertex\": " + std::to_string(i) +
      "}, \"target\": {\"vertex\": " + std::to_string(i) + "}}";
    path += std::string(i ? ",\"" : "\"") + name + "\"";
  }
  return "{\"format\": \"densecorr-landmarks\", \"version\": 1, \"landmarks\": [" + list +
    "], \"closed_paths\": [[" + path + "]]}";
}

double secondsToParse(const std::string& text)
{
  const auto start = std::chrono::steady_clock::now();
  try
  {
    densecorr::parseLandmarks(text, "benchmark.landmarks.json");
  }
  catch (const densecorr::Error&)
  {
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// count point landmarks scattered round the torus, up to a tenth of its
/// tube radius off the surface, on both sides.
densecorr::LandmarkFile pointLandmarks(int count)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * densecorr::pi);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  densecorr::LandmarkFile file;
  file.fileName = "benchmark.landmarks.json";
  for (int i = 0; i < count; ++i)
  {
    const double u = angle(random), v = angle(random), r = 1.0 + offset(random);
    densecorr::Landmark landmark;
    landmark.name = "p" + std::to_string(i);
    landmark.source.kind = densecorr::LandmarkLocation::Kind::Point;
    landmark.source.point = Eigen::Vector3d((3.0 + r * std::cos(v)) * std::cos(u),
      (3.0 + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    landmark.target = landmark.source;
    file.landmarks.push_back(landmark);
  }
  return file;
}

void timeResolution()
{
  const densecorr::TriangleMesh torus = densecorr::testing::torus(3.0, 1.0, 500, 500);
  std::printf("\n%10s %10s %12s %16s\n", "points", "triangles", "resolve s", "us/landmark");
  for (const int count : {10, 100, 1000})
  {
    const densecorr::LandmarkFile file = pointLandmarks(count);
    const auto start = std::chrono::steady_clock::now();
    densecorr::resolveLandmarks(file, densecorr::Side::Source, torus, "torus");
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
      "%10d %10d %12.3f %16.2f\n", count, torus.triangleCount(), seconds, 1e6 * seconds / count);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  const int largest = argc > 1 ? std::atoi(argv[1]) : 200000;
  std::printf(
    "%10s %10s %12s %16s %16s\n", "landmarks", "MB", "valid s", "rejected s", "us/landmark");
  for (int count = 12500; count <= largest; count *= 2)
  {
    const std::string valid = landmarkFile(count, false);
    const double parse = secondsToParse(valid);
    const double reject = secondsToParse(landmarkFile(count, true));
    std::printf("%10d %10.1f %12.3f %16.3f %16.2f\n", count, valid.size() / 1e6, parse, reject,
      1e6 * parse / count);
  }
  timeResolution();
  return 0;
}
