# The process-level memory policy (runtime/platform): an executable of its own,
# since the policy changes how the whole process allocates.
add_executable(platform_tests HugePagesTest.cpp FilePagesTest.cpp)
target_link_libraries(platform_tests PRIVATE imagin_math GTest::gtest GTest::gtest_main)
gtest_discover_tests(platform_tests DISCOVERY_TIMEOUT 60)
