# Micro-benchmark of the polynomial root finders and of the curved shapes'
# intersection tests: ns per solve / per test, fast and robust paths, and the
# share of torus rays that fall back to the robust one. The shapes' sources
# are compiled in directly (as in tests/unit/curved) so that the benchmark
# does not need the rest of the tracer.
add_executable(solvers_bench SolverBench.cpp
  ${CMAKE_SOURCE_DIR}/runtime/shapes/TorusShape.cpp
  ${CMAKE_SOURCE_DIR}/runtime/shapes/PrismShape.cpp
  ${CMAKE_SOURCE_DIR}/runtime/shapes/SorShape.cpp
  ${CMAKE_SOURCE_DIR}/runtime/shapes/Shape.cpp)
target_link_libraries(solvers_bench PRIVATE imagin_math)

# The issue's scene-level measure of `sturm on`: whole renders of small curved
# scenes with sturm off and on (the tracer, so it links the renderer).
add_executable(curved_scene_bench CurvedSceneBench.cpp)
target_link_libraries(curved_scene_bench PRIVATE imagin_render)
