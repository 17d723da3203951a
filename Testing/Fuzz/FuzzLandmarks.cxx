// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for landmark files (FORMATS.md): densecorr::parseLandmarks,
// then, for a file that parses, what the pipeline does with it next:
// resolveLandmarks() on a small fixed mesh for both sides (vertex and face
// indices checked against the mesh, points snapped onto it), and a round trip
// through writeLandmarks() / readLandmarks(), which must give the same file.
//
// A densecorr::Error is the expected answer to a bad file or to landmarks the
// mesh cannot hold. Anything else (a crash, a sanitizer report, a leak,
// another exception escaping, a result that breaks the documented promises)
// is a finding.
#include "FuzzTempFile.h"

#include "densecorr/Landmarks.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace
{
using densecorr::LandmarkFile;
using densecorr::LandmarkLocation;

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "FuzzLandmarks: %s\n", what.c_str());
  std::abort();
}

/// An octahedron (points 0-5, 8 triangles) and point 6 that no triangle uses,
/// so that "a vertex used by no triangle" is reachable.
densecorr::TriangleMesh fixedMesh()
{
  densecorr::TriangleMesh mesh;
  mesh.points.resize(7, 3);
  mesh.points << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 5, 5, 5;
  mesh.triangles.resize(8, 3);
  mesh.triangles << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return mesh;
}

void checkResolved(const std::vector<densecorr::SurfacePoint>& points,
  const std::vector<double>& snapDistances, const LandmarkFile& file,
  const densecorr::TriangleMesh& mesh)
{
  if (points.size() != file.landmarks.size() || snapDistances.size() != file.landmarks.size())
  {
    finding("resolveLandmarks returned the wrong number of points or distances");
  }
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const auto& p = points[i];
    if (p.triangle < 0 || p.triangle >= mesh.triangleCount())
    {
      finding(
        "landmark " + std::to_string(i) + " resolved to triangle " + std::to_string(p.triangle));
    }
    if (p.vertex >= mesh.vertexCount() ||
      (p.vertex >= 0 && (mesh.triangles.row(p.triangle).array() != p.vertex).all()))
    {
      finding("landmark " + std::to_string(i) + " resolved to vertex " + std::to_string(p.vertex) +
        " of a triangle without it");
    }
    double sum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(p.barycentric[k]) || p.barycentric[k] < 0.0)
      {
        finding("landmark " + std::to_string(i) + " resolved with weight " +
          std::to_string(p.barycentric[k]));
      }
      sum += p.barycentric[k];
    }
    if (std::abs(sum - 1.0) > 1e-9)
    {
      finding("landmark " + std::to_string(i) + " resolved with weights summing to " +
        std::to_string(sum));
    }
    if (std::isnan(snapDistances[i]) || snapDistances[i] < 0.0)
    {
      finding(
        "landmark " + std::to_string(i) + " has snap distance " + std::to_string(snapDistances[i]));
    }
  }
}

/// What a parsed file promises of its open paths (Landmarks.h): a closed
/// path to hang off, at least 2 landmarks each, in range, each starting on
/// a closed path or an earlier open path, no other landmark on any other path.
void checkOpenPaths(const LandmarkFile& file)
{
  if (file.openPaths.empty())
  {
    return;
  }
  if (file.closedPaths.empty())
  {
    finding("open paths without a closed path were accepted");
  }
  const int count = static_cast<int>(file.landmarks.size());
  // How often each landmark is on a closed path, starts an open path, or is
  // elsewhere on one.
  std::vector<int> onClosed(count, 0), onOpen(count, 0);
  for (const auto& path : file.closedPaths)
  {
    for (const int index : path)
    {
      ++onClosed[index];
    }
  }
  for (std::size_t j = 0; j < file.openPaths.size(); ++j)
  {
    const auto& path = file.openPaths[j];
    if (path.size() < 2)
    {
      finding("an open path of " + std::to_string(path.size()) + " landmarks was accepted");
    }
    for (const int index : path)
    {
      if (index < 0 || index >= count)
      {
        finding(
          "an open path names landmark " + std::to_string(index) + " of " + std::to_string(count));
      }
    }
    if (onClosed[path[0]] == 0 && onOpen[path[0]] == 0)
    {
      finding("open path " + std::to_string(j) + " starts on no earlier path");
    }
    for (std::size_t k = 1; k < path.size(); ++k)
    {
      if (onClosed[path[k]] > 0 || onOpen[path[k]] > 0)
      {
        finding("open path " + std::to_string(j) + " meets an earlier path past its start");
      }
      ++onOpen[path[k]];
    }
  }
}

void checkRoundTrip(const LandmarkFile& file)
{
  densecorr::fuzz::TempFile scratch(".landmarks.json");
  try
  {
    densecorr::writeLandmarks(file, scratch.path());
  }
  catch (const densecorr::Error& error)
  {
    finding(
      std::string("writeLandmarks refused a file that parseLandmarks accepted: ") + error.what());
  }
  LandmarkFile back;
  try
  {
    back = densecorr::readLandmarks(scratch.path());
  }
  catch (const densecorr::Error& error)
  {
    finding(std::string("readLandmarks refused what writeLandmarks wrote: ") + error.what());
  }
  if (back.landmarks.size() != file.landmarks.size() || back.closedPaths != file.closedPaths ||
    back.openPaths != file.openPaths)
  {
    finding("the round trip changed the landmark count or the closed or open paths");
  }
  for (std::size_t i = 0; i < file.landmarks.size(); ++i)
  {
    const auto& a = file.landmarks[i];
    const auto& b = back.landmarks[i];
    if (a.name != b.name || !densecorr::sameLocation(a.source, b.source) ||
      !densecorr::sameLocation(a.target, b.target))
    {
      finding("the round trip changed landmark " + std::to_string(i) + " ('" + a.name + "')");
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const densecorr::TriangleMesh mesh = fixedMesh();
  LandmarkFile file;
  try
  {
    file = densecorr::parseLandmarks(
      std::string(reinterpret_cast<const char*>(data), size), "fuzz.landmarks.json");
  }
  catch (const densecorr::Error&)
  {
    return 0;
  }

  // What a parsed file promises (Landmarks.h).
  const int count = static_cast<int>(file.landmarks.size());
  for (const auto& path : file.closedPaths)
  {
    if (path.size() < 3)
    {
      finding("a closed path of " + std::to_string(path.size()) + " landmarks was accepted");
    }
    for (int index : path)
    {
      if (index < 0 || index >= count)
      {
        finding(
          "a closed path names landmark " + std::to_string(index) + " of " + std::to_string(count));
      }
    }
  }
  checkOpenPaths(file);
  if (file.boundaryLandmarks().size() != file.landmarks.size())
  {
    finding("boundaryLandmarks() has the wrong size");
  }
  for (int i = 0; i < count; ++i)
  {
    if (file.indexOf(file.landmarks[i].name) != i)
    {
      finding("indexOf('" + file.landmarks[i].name + "') is not " + std::to_string(i));
    }
  }

  for (densecorr::Side side : {densecorr::Side::Source, densecorr::Side::Target})
  {
    std::vector<double> snapDistances;
    try
    {
      const auto points =
        densecorr::resolveLandmarks(file, side, mesh, "octahedron.off", &snapDistances);
      checkResolved(points, snapDistances, file, mesh);
    }
    catch (const densecorr::Error&)
    {
    }
  }

  checkRoundTrip(file);
  return 0;
}
