# densecorr's algorithms, free of VTK: Eigen matrices in and out. CGAL, Boost
# and JSON stay private to the .cxx files.
add_library(DenseCorrCore)
add_library(DenseCorr::Core ALIAS DenseCorrCore)
set_target_properties(DenseCorrCore PROPERTIES
  OUTPUT_NAME densecorr_core
  VERSION "${PROJECT_VERSION}")
target_compile_features(DenseCorrCore PUBLIC cxx_std_17)
target_link_libraries(DenseCorrCore
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL Boost::boost nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
# ABF++'s reduced system is factorised by CHOLMOD's supernodal Cholesky: with
# OpenBLAS it is 3-5 times faster than Eigen's own on 200k-face parts.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
target_include_directories(DenseCorrCore PRIVATE "${CHOLMOD_INCLUDE_DIR}")
target_link_libraries(DenseCorrCore PRIVATE "${CHOLMOD_LIBRARY}" "${SUITESPARSECONFIG_LIBRARY}")
# Private headers shared between areas (Common/CgalSurfaceMesh.h).
target_include_directories(DenseCorrCore PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
# CGAL's hole filling fairs its patches with Eigen's sparse solvers.
target_compile_definitions(DenseCorrCore PRIVATE CGAL_EIGEN3_ENABLED)
# CGAL's exact predicates need a strict floating point model.
target_compile_options(DenseCorrCore PRIVATE $<$<CXX_COMPILER_ID:GNU>:-frounding-math>)

# Each area adds its sources and its public headers (include/densecorr/).
foreach(area IN ITEMS Common Segmentation Parameterization Alignment Correspondence Evaluation
    Pipeline)
  add_subdirectory(${area})
  target_include_directories(DenseCorrCore PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${area}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endforeach()

install(TARGETS DenseCorrCore EXPORT DenseCorr
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
