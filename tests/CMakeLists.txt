# Unit tests (GoogleTest): one executable per area, in tests/unit/<area>/.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB UNIT_AREAS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*/CMakeLists.txt)
foreach(area_cmake ${UNIT_AREAS})
  get_filename_component(area_dir ${area_cmake} DIRECTORY)
  file(GLOB area_sources ${area_dir}/*.cpp)
  if(area_sources)   # an area still being written has no sources yet
    add_subdirectory(${area_dir})
  endif()
endforeach()

# Language conformance tests (lit + FileCheck).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lit/CMakeLists.txt)
  add_subdirectory(lit)
endif()
# The numerical stress suite of the curved primitives (issue 5).
add_subdirectory(stress)
# Golden pictures of every feature, with analytic checks (issues 4-6).
add_subdirectory(golden)
# Fuzzing: the parser under libFuzzer (built with clang when present), and
# mutations of the suite's scenes through the whole pipeline.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
