# A libFuzzer target for the lexer and parser (parseText on arbitrary bytes),
# and the pipeline mutation fuzzer (below).
# The main build uses g++, which has no libFuzzer: this one target is built
# by clang directly from the front end's sources, when clang++-19 is there.
set(IMAGINC_FUZZ_CLANG /usr/bin/clang++-19)
if(EXISTS ${IMAGINC_FUZZ_CLANG})
  file(GLOB FUZZ_FRONTEND_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/compiler/frontend/*.cpp)
  file(GLOB FUZZ_FRONTEND_HEADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/compiler/frontend/*.h)
  set(FUZZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ParserFuzzer.cpp ${FUZZ_FRONTEND_SOURCES}
                   ${CMAKE_SOURCE_DIR}/ir/SceneSchema.cpp)
  set(FUZZ_BIN ${CMAKE_CURRENT_BINARY_DIR}/fuzz_parser)
  add_custom_command(
    OUTPUT ${FUZZ_BIN}
    COMMAND ${IMAGINC_FUZZ_CLANG} -std=c++20 -g -O1 -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -I${CMAKE_SOURCE_DIR} ${FUZZ_SOURCES} -o ${FUZZ_BIN}
    DEPENDS ${FUZZ_SOURCES} ${FUZZ_FRONTEND_HEADERS} ${CMAKE_SOURCE_DIR}/ir/SceneSchema.h
            ${CMAKE_SOURCE_DIR}/ir/SceneSchema.def
    COMMENT "Building the parser fuzzer with clang (libFuzzer, ASan, UBSan)"
    VERBATIM)
  add_custom_target(fuzz_parser_bin ALL DEPENDS ${FUZZ_BIN})
  # Runs for IMAGINC_FUZZ_SECONDS (60 by default); any crash, leak, timeout or
  # broken AST invariant fails the test and leaves the input in fuzz-work/artifacts.
  add_test(NAME fuzz_parser
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh ${FUZZ_BIN} ${CMAKE_CURRENT_SOURCE_DIR}/corpus
                   ${CMAKE_CURRENT_SOURCE_DIR}/imagin.dict ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work)
  set_tests_properties(fuzz_parser PROPERTIES TIMEOUT 3600)
endif()

# Mutations of the project's own scenes through the whole pipeline (parse to
# render, pipeline_fuzz.py): a fixed seed and case count, so every run tries
# the same inputs; a crash, a hang, a failure without a message or a picture
# left by a failed run fails the test and keeps the input in pipeline-fuzz/.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME pipeline_fuzz
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_fuzz.py --imaginc $<TARGET_FILE:imaginc>
                   --root ${CMAKE_SOURCE_DIR} --cases 300 --seed 1 --work ${CMAKE_CURRENT_BINARY_DIR}/pipeline-fuzz)
  set_tests_properties(pipeline_fuzz PROPERTIES TIMEOUT 900)
  add_test(NAME pipeline_fuzz_classifier
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_fuzz.py --check-classifier)
endif()
