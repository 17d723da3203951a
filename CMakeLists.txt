cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's package configuration runs C checks (MPI, HDF5).
project(DenseCorr VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# VTK's module system refuses an absolute default destination without these.
include(GNUInstallDirs)
# Plugins and Python modules must be shared libraries.
set(BUILD_SHARED_LIBS ON)

option(DENSECORR_USE_PARAVIEW
  "Build against ParaView's VTK and build the ParaView plugin (off: any VTK >= 9.1, no plugin)" ON)
option(DENSECORR_WRAP_PYTHON "Build the Python package 'densecorr'" ON)
option(DENSECORR_BUILD_TESTING "Build the tests" ON)
option(DENSECORR_BUILD_BENCHMARKS "Build the benchmark programs (needs Google Benchmark)" ON)
option(DENSECORR_CORE_ONLY "Build only the VTK-free algorithms (Core) and their tests" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
# DENSECORR_SANITIZE (e.g. address,undefined) and DENSECORR_FUZZ (libFuzzer,
# clang): flags for every project target, so this comes before the first one.
include(DenseCorrSanitizers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED)
find_package(CGAL 5.0 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)

if(DENSECORR_CORE_ONLY)
  set(DENSECORR_USE_PARAVIEW OFF)
  set(DENSECORR_WRAP_PYTHON OFF)
  add_subdirectory(Core)
  densecorr_sanitizer_exceptions()
  if(DENSECORR_BUILD_TESTING)
    enable_testing()
    add_subdirectory(Testing)
  endif()
  return()
endif()

set(densecorr_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonSystem
  FiltersCore FiltersGeneral FiltersModeling FiltersSources
  IOCore IOGeometry IOLegacy IOPLY IOXML IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle)
if(DENSECORR_WRAP_PYTHON)
  list(APPEND densecorr_vtk_components Python WrappingPythonCore)
endif()

if(DENSECORR_USE_PARAVIEW)
  find_package(ParaView 5.10 REQUIRED)
  # ParaView brings its own VTK; the modules below link to it.
  find_package(VTK REQUIRED COMPONENTS ${densecorr_vtk_components}
    HINTS "${ParaView_DIR}/vtk")
else()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${densecorr_vtk_components})
endif()
if(DENSECORR_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
endif()

add_subdirectory(Core)
densecorr_sanitizer_exceptions()

# The VTK modules: one per area of the pipeline, each a thin adapter over Core.
vtk_module_find_modules(densecorr_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters")
vtk_module_scan(
  MODULE_FILES ${densecorr_module_files}
  PROVIDES_MODULES densecorr_modules
  WANT_BY_DEFAULT ON
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${densecorr_modules}
  INSTALL_EXPORT DenseCorr
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/densecorr"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/densecorr"
  VERSION "${PROJECT_VERSION}")

if(DENSECORR_WRAP_PYTHON)
  add_subdirectory(Wrapping/Python)
endif()
if(DENSECORR_USE_PARAVIEW)
  add_subdirectory(Wrapping/ParaView)
endif()

add_subdirectory(Apps)

if(DENSECORR_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif()
