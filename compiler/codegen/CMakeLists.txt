# The LLVM back end. LLVM's headers stay private to this library: Codegen.h,
# the seam, includes none of them.
file(GLOB CODEGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER CODEGEN_SOURCES EXCLUDE REGEX "BackendEntry\\.cpp$")   # the module's own (below)
add_library(imagin_codegen STATIC ${CODEGEN_SOURCES})

target_include_directories(imagin_codegen SYSTEM PRIVATE ${LLVM_INCLUDE_DIRS})
separate_arguments(IMAGIN_LLVM_DEFINITIONS NATIVE_COMMAND "${LLVM_DEFINITIONS}")
target_compile_options(imagin_codegen PRIVATE ${IMAGIN_LLVM_DEFINITIONS})
# The single shared libLLVM (toolchain.md): fast links, no static components.
# imagin_exe_main: the scene runner and render options jitRender shares with executables.
target_link_libraries(imagin_codegen PUBLIC imagin_cache imagin_exe_main imagin_render imagin_scene imagin_ir PRIVATE LLVM)
if(TARGET imagin_eval)
  target_link_libraries(imagin_codegen PUBLIC imagin_eval)
  target_compile_definitions(imagin_codegen PRIVATE IMAGIN_HAVE_EVAL=1)
endif()

# What compileExecutable links a render executable against, found in the
# build tree first, then in the installed layout (PREFIX/lib/imaginc).
set(IMAGIN_RUNTIME_LIBS imagin_exe_main imagin_video imagin_render imagin_scene imagin_math imagin_ir)
set(runtime_paths "")
foreach(lib ${IMAGIN_RUNTIME_LIBS})
  if(TARGET ${lib})
    list(APPEND runtime_paths "$<TARGET_FILE:${lib}>")
  endif()
endforeach()
list(JOIN runtime_paths "|" runtime_paths_joined)
# The system libraries the runtime needs besides png, pthread and m:
# the dynamic loader's (imagin_video opens FFmpeg's libraries with dlopen).
set(system_libs "")
foreach(lib ${CMAKE_DL_LIBS})
  list(APPEND system_libs "-l${lib}")
endforeach()
list(JOIN system_libs "|" system_libs_joined)
list(JOIN IMAGIN_STATIC_RUNTIME_LINK_FLAGS "|" static_runtime_joined)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/ExecutableLinker.cpp PROPERTIES
  COMPILE_DEFINITIONS "IMAGIN_RUNTIME_LIBS_BUILD=\"${runtime_paths_joined}\";IMAGIN_INSTALL_LIBDIR=\"${CMAKE_INSTALL_PREFIX}/lib/imaginc\";IMAGIN_SYSTEM_LIBS=\"${system_libs_joined}\";IMAGIN_STATIC_RUNTIME_FLAGS=\"${static_runtime_joined}\"")

# The back end as imaginc opens it (BackendApi.h): a shared module with the
# code generator's objects and libLLVM, and nothing else. The runtime, IR,
# evaluator and front-end symbols it uses are left undefined and bound, when
# imaginc opens it, to imaginc's own (imaginc exports them), so the process
# has one copy of the runtime and its state. The tests and benchmarks link
# imagin_codegen statically instead.
set_target_properties(imagin_codegen PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(imaginc_backend MODULE ${CMAKE_CURRENT_SOURCE_DIR}/BackendEntry.cpp)
add_dependencies(imaginc_backend imagin_codegen)
target_link_libraries(imaginc_backend PRIVATE
  -Wl,--whole-archive $<TARGET_FILE:imagin_codegen> -Wl,--no-whole-archive LLVM)
set_target_properties(imaginc_backend PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/imaginc
  OUTPUT_NAME imaginc_backend)
install(TARGETS imaginc_backend LIBRARY DESTINATION lib/imaginc)
