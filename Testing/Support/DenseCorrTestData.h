// SPDX-License-Identifier: GPL-3.0-or-later
// Where the tests find their meshes: the environment ctest sets up.
#ifndef DenseCorrTestData_h
#define DenseCorrTestData_h

#include "densecorr/OFFReader.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace densecorr::testing
{

inline std::string environmentPath(const char* variable)
{
  const char* value = std::getenv(variable);
  if (!value || !*value)
  {
    throw std::runtime_error(std::string(variable) + " is not set: run the tests through ctest");
  }
  return value;
}

/// Path of one of CGAL's demo meshes, e.g. cgalMeshPath("bull").
inline std::string cgalMeshPath(const std::string& name)
{
  return environmentPath("DENSECORR_CGAL_MESHES") + "/" + name + ".off";
}

inline TriangleMesh cgalMesh(const std::string& name)
{
  return readOFF(cgalMeshPath(name));
}

/// Path of a file in the repository's Data/ folder.
inline std::string dataPath(const std::string& name)
{
  return environmentPath("DENSECORR_DATA") + "/" + name;
}

/// Path of a file in Testing/Data (landmark files written for the tests).
inline std::string testingDataPath(const std::string& name)
{
  return environmentPath("DENSECORR_TESTING_DATA") + "/" + name;
}

/// A scratch path for a test's output files.
inline std::string outputPath(const std::string& name)
{
  return environmentPath("DENSECORR_TEST_OUTPUT") + "/" + name;
}

} // namespace densecorr::testing

#endif
