// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for the OFF reader (densecorr::readOFF from a stream).
//
// A densecorr::Error is the expected answer to a bad file. Anything else (a
// crash, a sanitizer report, a leak, another exception escaping, a mesh that
// breaks the reader's own promises) is a finding. A mesh that reads is also
// handed to validateMesh(), which must cope with whatever the reader let
// through (out-of-range corners, NaN points, ...).
#include "densecorr/MeshValidation.h"
#include "densecorr/OFFReader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  densecorr::TriangleMesh mesh;
  try
  {
    mesh = densecorr::readOFF(in, "fuzz.off");
  }
  catch (const densecorr::Error&)
  {
    return 0;
  }
  const densecorr::MeshReport report = densecorr::validateMesh(mesh);
  if (report.points != mesh.vertexCount() || report.triangles != mesh.triangleCount())
  {
    std::fprintf(stderr, "validateMesh counts %d points, %d triangles of a mesh with %d, %d\n",
      report.points, report.triangles, mesh.vertexCount(), mesh.triangleCount());
    std::abort();
  }
  try
  {
    densecorr::requireUsableMesh(mesh, "fuzz.off");
  }
  catch (const densecorr::Error&)
  {
    if (report.usable())
    {
      std::fprintf(stderr, "requireUsableMesh threw on a usable mesh\n");
      std::abort();
    }
    return 0;
  }
  if (!report.usable())
  {
    std::fprintf(
      stderr, "requireUsableMesh accepted an unusable mesh:\n%s\n", report.errors().c_str());
    std::abort();
  }
  (void)report.summary();
  return 0;
}
