# Every .cxx of this area belongs to the Core library.
file(GLOB area_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
target_sources(DenseCorrCore PRIVATE ${area_sources})
