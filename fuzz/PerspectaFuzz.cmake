# Fuzz targets (issue 16). One line adds a target:
#
#   perspecta_add_fuzz_target(<name> SOURCES <entry.cpp>... [LIBRARIES <lib>...] CORPUS <folder>...)
#
# <entry.cpp> defines `extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t)`; use
# fuzz/fuzz_support.hpp so that only InvalidInput counts as a clean answer to bad input.
# CORPUS folders hold the seed inputs; `DATA:<sub>` names ${PERSPECTA_DATA}/<sub> (resolved
# when run), a relative folder is under ${PERSPECTA_FUZZ_CORPUS_DIR} (filled by fuzz/make_corpus).
#
# Every build (gcc or clang) gets fuzz_<name>_replay and the ctest entry fuzz.<name>.replay,
# which runs the entry over every corpus file (a regression run of seconds; skipped when no
# corpus file exists). With -DPERSPECTA_FUZZ=ON and clang, fuzz_<name> is the libFuzzer binary
# (built with -fsanitize=fuzzer,address,undefined); scripts/fuzz builds and runs them all.
option(PERSPECTA_FUZZ "Build libFuzzer targets (clang only; scripts/fuzz configures build-fuzz)" OFF)
set(PERSPECTA_FUZZ_CORPUS_DIR ${CMAKE_BINARY_DIR}/fuzz-corpus CACHE PATH "Generated seed corpora of the fuzz targets")
set(PERSPECTA_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
add_custom_target(perspecta_fuzz_targets)
if(PERSPECTA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PERSPECTA_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage instrumentation and sanitizers for all code the targets link, not only the entries.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(perspecta_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;CORPUS" ${ARGN})
  set(corpus "")
  foreach(dir ${ARG_CORPUS})
    if(dir MATCHES "^DATA:" OR IS_ABSOLUTE "${dir}")
      list(APPEND corpus "${dir}")
    else()
      list(APPEND corpus "${PERSPECTA_FUZZ_CORPUS_DIR}/${dir}")
    endif()
  endforeach()
  # The seed folders, one a line, for scripts/fuzz.
  string(REPLACE ";" "\n" seeds "${corpus}")
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz/${name}.seeds "${seeds}\n")

  if(NOT TARGET perspecta_fuzz_replay_main)
    add_library(perspecta_fuzz_replay_main STATIC ${PERSPECTA_FUZZ_DIR}/replay_main.cpp)
    target_link_libraries(perspecta_fuzz_replay_main PUBLIC perspecta_sdk)
  endif()
  add_executable(fuzz_${name}_replay ${ARG_SOURCES})
  target_include_directories(fuzz_${name}_replay PRIVATE ${PERSPECTA_FUZZ_DIR})
  target_link_libraries(fuzz_${name}_replay PRIVATE perspecta_fuzz_replay_main perspecta_sdk ${ARG_LIBRARIES})
  add_dependencies(perspecta_fuzz_targets fuzz_${name}_replay)
  if(PERSPECTA_BUILD_TESTS)
    add_test(NAME fuzz.${name}.replay COMMAND fuzz_${name}_replay ${corpus})
    set_tests_properties(fuzz.${name}.replay PROPERTIES
      SKIP_RETURN_CODE 77 TIMEOUT 300 FIXTURES_REQUIRED perspecta_fuzz_corpus
      ENVIRONMENT "PERSPECTA_FUZZ_PLUGIN_DIR=${PERSPECTA_PLUGIN_OUTPUT_DIR}")
  endif()
  if(PERSPECTA_FUZZ)
    add_executable(fuzz_${name} ${ARG_SOURCES})
    target_include_directories(fuzz_${name} PRIVATE ${PERSPECTA_FUZZ_DIR})
    target_link_libraries(fuzz_${name} PRIVATE perspecta_sdk ${ARG_LIBRARIES})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(perspecta_fuzz_targets fuzz_${name})
  endif()
endfunction()
