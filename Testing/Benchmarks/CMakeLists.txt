# Benchmark programs, one per stage: they print the figures the issues ask for.
# Each Benchmark<Name>.cxx becomes the program bin/Benchmark<Name>.
find_package(benchmark REQUIRED)
file(GLOB benchmark_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Benchmark*.cxx")
foreach(source IN LISTS benchmark_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE DenseCorr::Core benchmark::benchmark CGAL::CGAL)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Support")
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-frounding-math>)
endforeach()
