# From the host tree (tests/CMakeLists.txt): builds the fuzz tree with clang as
# an external project in build/host/fuzz (part of the normal build), and adds
# one ctest per harness that runs its corpus and fuzzes for a few seconds
# (LM_FUZZ_TEST_SECONDS). `make fuzz` runs them for FUZZ_SECONDS each.
include(${CMAKE_CURRENT_LIST_DIR}/fuzzers.cmake)
set(LM_FUZZ_TEST_SECONDS 3 CACHE STRING "seconds each fuzz harness runs in ctest")

find_program(LM_CLANGXX NAMES clang++-14 clang++)
find_program(LM_CLANG NAMES clang-14 clang)
set(LM_LIBFUZZER "")
if(LM_CLANGXX)
  execute_process(COMMAND ${LM_CLANGXX} -print-file-name=libclang_rt.fuzzer-x86_64.a OUTPUT_VARIABLE LM_LIBFUZZER
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${LM_LIBFUZZER}" OR NOT EXISTS "${LM_LIBFUZZER}")
    # clang prints resource-dir/lib/linux/... only when the file is there
    execute_process(COMMAND ${LM_CLANGXX} -print-resource-dir OUTPUT_VARIABLE lm_rd OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(LM_LIBFUZZER "${lm_rd}/lib/linux/libclang_rt.fuzzer-x86_64.a")
  endif()
endif()

if(NOT LM_CLANGXX OR NOT LM_CLANG OR NOT EXISTS "${LM_LIBFUZZER}")
  message(STATUS "fuzz: no clang with libFuzzer (Debian: clang-14 libclang-rt-14-dev); fuzz tests skipped")
  return()
endif()

include(ExternalProject)
set(LM_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)
ExternalProject_Add(lm_fuzz
  SOURCE_DIR ${PROJECT_SOURCE_DIR}
  BINARY_DIR ${LM_FUZZ_DIR}
  CMAKE_ARGS -DLM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=${LM_CLANGXX}
             -DCMAKE_C_COMPILER=${LM_CLANG}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  STEP_TARGETS build)

foreach(name ${LM_FUZZERS})
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_LIST_DIR}/run.sh ${LM_FUZZ_DIR} ${LM_FUZZ_TEST_SECONDS} ${name})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
