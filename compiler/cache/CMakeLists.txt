# The caches of compiled code (LLVM-free): the directory and its file helpers,
# the fingerprint, and --jit's scene cache of shared objects.
file(GLOB CACHE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(imagin_cache STATIC ${CACHE_SOURCES})
target_link_libraries(imagin_cache PUBLIC imagin_exe_main imagin_scene imagin_ir ${CMAKE_DL_LIBS})
