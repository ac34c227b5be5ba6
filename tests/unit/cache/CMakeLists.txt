# Unit tests of the compiled-code caches: the fingerprint, the scene
# fingerprint, the shader bindings the --jit scene cache keeps.
file(GLOB CACHE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cache_tests ${CACHE_TEST_SOURCES})
target_link_libraries(cache_tests PRIVATE imagin_cache imagin_scene imagin_math GTest::gtest_main)
gtest_discover_tests(cache_tests DISCOVERY_TIMEOUT 60)
