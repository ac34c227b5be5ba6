# Unit tests of the polynomial root finders (runtime/solvers/).
add_executable(solvers_tests
  PolynomialTestSupport.cpp
  DoubleDoubleTest.cpp
  ClosedFormTest.cpp
  IntervalRootsTest.cpp
  RootSolverTest.cpp
  FastIntervalTest.cpp
  FirstRootTest.cpp
  EntryPointsTest.cpp
  BernsteinRootTest.cpp)
target_link_libraries(solvers_tests PRIVATE imagin_math GTest::gtest_main)
gtest_discover_tests(solvers_tests)
