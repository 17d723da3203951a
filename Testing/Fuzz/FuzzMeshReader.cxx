// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness for the mesh reader front end, densecorr::vtk::readMesh():
// the extension picks the reader (ours for .off, VTK's or ours for .ply,
// .stl, .obj, .vtk, .vtp) and the mesh is triangulated in order and validated
// (vtkDCMeshReader with Validate on, its default: toTriangleMesh and
// requireUsableMesh). The first byte of the input chooses the extension; the
// rest is written to a scratch file (FuzzTempFile.h) whose path is read.
//
// A densecorr::Error is the expected answer to a bad file, except those with
// which vtkDCAlgorithm reports a different exception it caught ("internal
// error: ...", "out of memory"): those, a crash, a sanitizer report, a leak,
// any other exception escaping, and an accepted mesh that is not usable are
// findings. Only our code is coverage-guided: VTK is Debian's gcc build.
#include "FuzzTempFile.h"

#include "vtkDCPolyDataConversion.h"

#include "densecorr/MeshValidation.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
const char* const extensions[] = {".off", ".ply", ".stl", ".obj", ".vtk", ".vtp"};
constexpr std::size_t extensionCount = sizeof(extensions) / sizeof(extensions[0]);

bool startsWith(const std::string& text, const char* prefix)
{
  return text.rfind(prefix, 0) == 0;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  static const bool quiet = []
  {
    // VTK's readers print every complaint; they still reach the observers
    // that turn them into densecorr::Error, only the printing goes.
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    // Some complaints go straight to VTK's logger.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    return true;
  }();
  (void)quiet;
  if (size == 0)
  {
    return 0;
  }
  const char* extension = extensions[data[0] % extensionCount];
  densecorr::fuzz::TempFile file(extension, data + 1, size - 1);

  vtkSmartPointer<vtkPolyData> polyData;
  try
  {
    polyData = densecorr::vtk::readMesh(file.path());
  }
  catch (const densecorr::Error& error)
  {
    const std::string message = error.what();
    if (startsWith(message, "internal error:") || startsWith(message, "out of memory"))
    {
      std::fprintf(stderr, "FuzzMeshReader: %s: %s\n", extension, message.c_str());
      std::abort();
    }
    return 0;
  }
  // readMesh validated it already; a mesh it returns must pass again.
  try
  {
    const auto mesh = densecorr::vtk::toTriangleMesh(polyData, file.path());
    densecorr::requireUsableMesh(mesh, file.path());
  }
  catch (const densecorr::Error& error)
  {
    std::fprintf(stderr, "FuzzMeshReader: readMesh returned an unusable %s mesh: %s\n", extension,
      error.what());
    std::abort();
  }
  return 0;
}
