# Unit tests of the curved primitives (issue 5): torus, prism, surface of
# revolution, text. The shapes' sources are compiled in directly, with the
# shared part of the Shape interface, so these tests do not depend on the rest
# of the tracer being buildable.
file(GLOB CURVED_SHAPE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/runtime/shapes/Torus*.cpp
     ${CMAKE_SOURCE_DIR}/runtime/shapes/Prism*.cpp
     ${CMAKE_SOURCE_DIR}/runtime/shapes/Sor*.cpp
     ${CMAKE_SOURCE_DIR}/runtime/shapes/Text*.cpp
     ${CMAKE_SOURCE_DIR}/runtime/shapes/Glyph*.cpp
     ${CMAKE_SOURCE_DIR}/runtime/shapes/FreeTypeLibrary.cpp)
file(GLOB CURVED_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(curved_tests ${CURVED_TEST_SOURCES} ${CURVED_SHAPE_SOURCES}
               ${CMAKE_SOURCE_DIR}/runtime/shapes/Shape.cpp)
# The tests call FreeType themselves (to check the layout against it); the
# shapes open it with dlopen, which then finds it loaded.
target_link_libraries(curved_tests PRIVATE imagin_math Freetype::Freetype ${CMAKE_DL_LIBS} GTest::gtest_main)
target_compile_definitions(curved_tests PRIVATE
  IMAGIN_TEST_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
gtest_discover_tests(curved_tests)
