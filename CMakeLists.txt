cmake_minimum_required(VERSION 3.20)
project(imaginc VERSION 0.1.0 LANGUAGES C CXX)

# The pipeline, folder by folder:
#   compiler/frontend  text -> AST (lexer, parser, imports, diagnostics)
#   compiler/lower     AST -> checked IR
#   ir/                the IR, its printer, verifier and evaluator
#   compiler/codegen   IR -> LLVM IR -> native code (ORC JIT or object file)
#   runtime/           what compiled scenes link against: scene builder, tracer, pictures
#   compiler/driver    the imaginc command

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# No fast-math anywhere: the evaluator, the JIT and render executables must agree bit for bit.
# -fno-math-errno changes no result (nothing reads errno after a math call; the
# generated code already treats the math functions as free of side effects): it
# lets sqrt be one instruction, not a test and a call for negative operands, at
# every normalisation of the tracer.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -fno-fast-math -ffp-contract=off -fno-math-errno)

# Link with lld when it is there (much faster than bfd for LLVM).
if(EXISTS /usr/lib/llvm-19/bin/ld.lld)
  add_link_options(-B/usr/lib/llvm-19/bin -fuse-ld=lld)
endif()

# How imaginc and the render executables it links are linked (the driver's
# CMakeLists.txt and compiler/codegen/ExecutableLinker.cpp both read this).
# Every command starts a process, and a page fault is slow on the benchmark
# machine: the dynamic loader's work for libstdc++ (mapping it, relocating
# against it) cost 0.5-2 ms of the 12 ms of a cached `imaginc --jit` at 1x1,
# and 2-3.5 ms of a render executable's 8.5-10 ms start. So the C++ runtime
# is linked in statically, with its symbols kept out of the exports: the LLVM
# back end, when imaginc opens it, and any library opened at run time bind to
# libstdc++.so as they were built to, not to this copy (two copies that never
# mix: objects crossing between them are allocated and freed through malloc
# either way). Not position-independent: nothing of the executable's own is
# relocated at start.
set(IMAGIN_STATIC_RUNTIME_LINK_FLAGS -static-libstdc++ -static-libgcc -no-pie
    "-Wl,--exclude-libs,libstdc++.a:libsupc++.a:libgcc.a:libgcc_eh.a")

set(IMAGINC_INCLUDE_DIR_INSTALLED "${CMAKE_INSTALL_PREFIX}/share/imaginc/include")
set(IMAGINC_INCLUDE_DIR_BUILD "${CMAKE_SOURCE_DIR}/include")

find_package(LLVM 19.1 CONFIG REQUIRED HINTS /usr/lib/llvm-19/lib/cmake/llvm)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)   # PNG writing deflates strips in parallel itself (runtime/image/PngWrite.cpp)
find_package(Threads REQUIRED)

# Every target includes paths from the repository root: "ir/IR.h", "runtime/scene/Scene.h".
include_directories(${CMAKE_SOURCE_DIR})

enable_testing()

add_subdirectory(ir)
add_subdirectory(runtime)
add_subdirectory(compiler)
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
add_subdirectory(tests)

install(DIRECTORY include/ DESTINATION share/imaginc/include)
