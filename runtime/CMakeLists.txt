# The runtime: what JIT-compiled scenes and render executables link against.
# No LLVM here: render executables must run without it.

# Vector math, transforms, sampling, polynomial solvers.
# Polynomial root finders (curved primitives) and Perlin noise are foundations too.
file(GLOB MATH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/solvers/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/noise/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/platform/*.cpp)
add_library(imagin_math STATIC ${MATH_SOURCES})

# The scene builder and the C interface of compiled scene code.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/abi/*.cpp)
add_library(imagin_scene STATIC ${SCENE_SOURCES})
target_link_libraries(imagin_scene PUBLIC imagin_math imagin_ir)

# The tracer: cameras, shapes, acceleration, lights, materials, pictures.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/accel/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/texture/*.cpp)
add_library(imagin_render STATIC ${RENDER_SOURCES})
target_link_libraries(imagin_render PUBLIC imagin_scene imagin_math PNG::PNG ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})
# FreeType's headers only: text objects open the library with dlopen on first
# use (shapes/FreeTypeLibrary.h), so that no other command maps it at start.
target_include_directories(imagin_render PUBLIC $<TARGET_PROPERTY:Freetype::Freetype,INTERFACE_INCLUDE_DIRECTORIES>)

# The main() of render executables: parses render options, builds the scene
# (from embedded data or by running the compiled script), renders.
file(GLOB EXE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exe/*.cpp)
if(EXE_SOURCES)
  add_library(imagin_exe_main STATIC ${EXE_SOURCES})
  target_link_libraries(imagin_exe_main PUBLIC imagin_render)
endif()

# Video encoding of animations (FFmpeg's libraries) and tiles of distributed renders.
# Only FFmpeg's headers are used at build time: the libraries are opened with
# dlopen when a video is first written or read (video/FfmpegLibrary.h), so a
# still render does not load FFmpeg's ~130 shared libraries.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG libavcodec libavformat libswscale libavutil)
file(GLOB VIDEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/video/*.cpp)
if(VIDEO_SOURCES AND FFMPEG_FOUND)
  add_library(imagin_video STATIC ${VIDEO_SOURCES})
  target_include_directories(imagin_video PRIVATE ${FFMPEG_INCLUDE_DIRS})
  target_link_libraries(imagin_video PUBLIC imagin_render ${CMAKE_DL_LIBS})
endif()

# Every function and datum of the runtime in its own section, so that the
# linker of render executables (--gc-sections, compiler/codegen/
# ExecutableLinker.cpp) drops what the scene's module does not reach: the
# fifteen tracer variants it does not name (Integrator.h), and with them fog,
# refraction and Fresnel code a scene without fog or transparency never runs.
foreach(lib imagin_math imagin_scene imagin_render imagin_exe_main imagin_video)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE -ffunction-sections -fdata-sections)
  endif()
endforeach()

# imaginc --jit and render executables write animations (numbered pictures,
# videos) and tiles through imagin_video: FFmpeg's libraries are required.
if(TARGET imagin_exe_main)
  if(NOT TARGET imagin_video)
    message(FATAL_ERROR "FFmpeg's development packages are needed for animations and videos "
                        "(Debian: libavcodec-dev libavformat-dev libswscale-dev libavutil-dev)")
  endif()
  target_link_libraries(imagin_exe_main PUBLIC imagin_video)
endif()
