# bench/scale (issue 7, scale): BVH build time, bytes per sphere of the
# renderer's structures, 640x480 1 spp frame time and time per ray for
# 10^3 … 10^6 spheres (scale_bench); time against RMSE of adaptive and uniform
# sampling on the soft-shadow / depth-of-field / fog scene (adaptive_bench).
add_executable(scale_bench ScaleBench.cpp SphereField.cpp)
target_link_libraries(scale_bench PRIVATE imagin_render)

add_executable(adaptive_bench AdaptiveBench.cpp)
target_link_libraries(adaptive_bench PRIVATE imagin_render imagin_frontend imagin_lower imagin_eval imagin_scene
                      imagin_ir)
target_compile_definitions(adaptive_bench PRIVATE IMAGIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A quick run (10^3 and 10^4 spheres at 160x120), so the benchmark never rots:
# both rows printed, each with a positive count of nodes a ray.
add_test(NAME scale_bench_quick COMMAND scale_bench --quick)
set_tests_properties(scale_bench_quick PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "\n +1000 [^\n]* [1-9][0-9]*\\.[0-9]+ +[0-9.]+ +[0-9.]+\n +10000 [^\n]* [1-9][0-9]*\\.[0-9]+ +[0-9.]+ +[0-9.]+\n")
