add_executable(imaginc main.cpp Backend.cpp DriverOptions.cpp Pipeline.cpp WatchMode.cpp FileWatcher.cpp)
# imaginc does not link LLVM: the back end is a module it opens when a command
# needs it (compiler/codegen/BackendApi.h). It carries every object of the
# libraries below, and exports their symbols, for that module to bind to.
set(driver_libs imagin_frontend imagin_lower imagin_cache imagin_eval imagin_exe_main imagin_video imagin_render
    imagin_scene imagin_math imagin_ir)
set(whole_archives "")
foreach(lib ${driver_libs})
  list(APPEND whole_archives "$<TARGET_FILE:${lib}>")
endforeach()
# The archives whole first; then as targets, for their own dependencies
# (libpng, FreeType, zlib, threads) and the build order.
target_link_libraries(imaginc PRIVATE -Wl,--whole-archive ${whole_archives} -Wl,--no-whole-archive
                      ${driver_libs} ${CMAKE_DL_LIBS})
set_target_properties(imaginc PROPERTIES ENABLE_EXPORTS ON)
# Every command starts the process, and a page fault is slow on the benchmark
# machine: the dynamic loader's work for libstdc++ (mapping it, relocating
# against it) cost 0.5-2 ms of the 12 ms of a cached `--jit` at 1x1 (medians
# of interleaved runs, by the machine's mood). So the C++ runtime is linked in
# statically, and its symbols are kept out of the exports: the back end and
# LLVM, when a command opens them, bind to libstdc++.so as they were built to,
# not to this copy (two copies that never mix: objects crossing between them
# are allocated and freed through malloc either way). Not position-independent:
# no relocations of the executable's own pointers at start (another 0.5 ms).
target_link_options(imaginc PRIVATE -static-libstdc++ -static-libgcc -no-pie
                    "LINKER:--exclude-libs,libstdc++.a:libsupc++.a:libgcc.a:libgcc_eh.a")
add_dependencies(imaginc imaginc_backend)
target_compile_definitions(imaginc PRIVATE
  IMAGINC_SOURCE_INCLUDE_DIR="${CMAKE_SOURCE_DIR}/include"
  IMAGINC_VERSION="${PROJECT_VERSION}")
install(TARGETS imaginc RUNTIME DESTINATION bin)
# The runtime libraries compiled render executables are linked against
# (compiler/codegen/ExecutableLinker.cpp looks for them in PREFIX/lib/imaginc).
install(TARGETS imagin_exe_main imagin_video imagin_render imagin_scene imagin_math imagin_ir
        ARCHIVE DESTINATION lib/imaginc)
