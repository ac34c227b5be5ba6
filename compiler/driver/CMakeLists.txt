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
# (libpng, zlib, threads, the dynamic loader) and the build order.
target_link_libraries(imaginc PRIVATE -Wl,--whole-archive ${whole_archives} -Wl,--no-whole-archive
                      ${driver_libs} ${CMAKE_DL_LIBS})
set_target_properties(imaginc PROPERTIES ENABLE_EXPORTS ON)
# The C++ runtime linked in, not position-independent: why, in the top CMakeLists.txt.
target_link_options(imaginc PRIVATE ${IMAGIN_STATIC_RUNTIME_LINK_FLAGS})
add_dependencies(imaginc imaginc_backend)
target_compile_definitions(imaginc PRIVATE
  IMAGINC_SOURCE_INCLUDE_DIR="${CMAKE_SOURCE_DIR}/include"
  IMAGINC_VERSION="${PROJECT_VERSION}")
install(TARGETS imaginc RUNTIME DESTINATION bin)
# The runtime libraries compiled render executables are linked against
# (compiler/codegen/ExecutableLinker.cpp looks for them in PREFIX/lib/imaginc).
install(TARGETS imagin_exe_main imagin_video imagin_render imagin_scene imagin_math imagin_ir
        ARCHIVE DESTINATION lib/imaginc)
