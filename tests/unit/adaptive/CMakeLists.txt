# Adaptive sampling, decorrelated low-discrepancy dimensions, determinism for
# a seed whatever the thread count, and the compact sphere set (issue 7).
file(GLOB ADAPTIVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The option parser of render executables needs their library (and its tiles
# and frame patterns, in imagin_video): without them, the rest still builds.
if(NOT (TARGET imagin_exe_main AND TARGET imagin_video))
  list(FILTER ADAPTIVE_TEST_SOURCES EXCLUDE REGEX "SppMinOptionTest\\.cpp$")
endif()
add_executable(adaptive_tests ${ADAPTIVE_TEST_SOURCES})
target_link_libraries(adaptive_tests PRIVATE imagin_render GTest::gtest GTest::gtest_main)
if(TARGET imagin_exe_main AND TARGET imagin_video)
  target_link_libraries(adaptive_tests PRIVATE imagin_exe_main imagin_video)
endif()
gtest_discover_tests(adaptive_tests DISCOVERY_TIMEOUT 60)
