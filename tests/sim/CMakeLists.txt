# Simulator tests: every *_test.cpp here (and in subfolders) is one executable.
# Unit tests mirror sim/src; firmware_*_test.cpp run the real firmware ELF from
# the AVR build tree; *.cmake files add CLI-level tests of lmsim.
set(LM_FIRMWARE_ELF "${PROJECT_SOURCE_DIR}/build/avr/bin/linemaster.elf" CACHE FILEPATH
    "Firmware ELF the simulated tests run")

# libsimavr frees neither some IRQ names nor pools at exit; those are not ours
# to fix, so LeakSanitizer stays off for sim tests.
set(LM_SIM_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")

function(lm_sim_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lm_sim_sanitized GTest::gtest GTest::gtest_main lm_warnings lm_sanitize)
  target_compile_definitions(${name} PRIVATE LM_FIRMWARE_ELF="${LM_FIRMWARE_ELF}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${LM_SIM_TEST_ENV}")
endfunction()

file(GLOB_RECURSE LM_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${LM_SIM_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  lm_sim_test(sim_${stem} ${src})
endforeach()

file(GLOB LM_SIM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${LM_SIM_CLI_TESTS})
  include(${f})
endforeach()

# Tests that lmsim reports what the ELF under test does run a variant built
# next to it: linemaster_variant.elf (tuned obstacle_mm 300 instead of 250).
get_filename_component(LM_AVR_BIN_DIR ${LM_FIRMWARE_ELF} DIRECTORY)
foreach(t sim_results_firmware_test sim_session_test)
  if(TARGET ${t})
    target_compile_definitions(${t} PRIVATE LM_FIRMWARE_VARIANT_ELF="${LM_AVR_BIN_DIR}/linemaster_variant.elf")
  endif()
endforeach()

# The cross-target vectors compile into the host test as well.
if(TARGET sim_core_vectors_test)
  target_sources(sim_core_vectors_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/vectors/core_vectors.cpp)
  target_include_directories(sim_core_vectors_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/vectors)
  target_compile_definitions(sim_core_vectors_test PRIVATE LM_AVR_BIN_DIR="${LM_AVR_BIN_DIR}")
  target_link_libraries(sim_core_vectors_test PRIVATE lm_core_sanitized)  # the host side of the vectors
endif()
