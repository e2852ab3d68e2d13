# Simulator tests. Unit tests of sim/ mirror its sources; firmware_in_loop_test
# runs the real firmware ELF from the AVR build tree.
set(LM_FIRMWARE_ELF "${PROJECT_SOURCE_DIR}/build/avr/bin/linemaster.elf" CACHE FILEPATH
    "Firmware ELF the simulated tests run")

# libsimavr frees neither its core struct's IRQ names nor some pools at exit;
# those are not ours to fix, so LeakSanitizer stays off for sim tests.
set(LM_SIM_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")

function(lm_sim_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lm_sim_sanitized GTest::gtest GTest::gtest_main lm_warnings lm_sanitize)
  target_compile_definitions(${name} PRIVATE LM_FIRMWARE_ELF="${LM_FIRMWARE_ELF}"
                                             LM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ENVIRONMENT "${LM_SIM_TEST_ENV}")
endfunction()

lm_sim_test(sim_firmware_in_loop_test firmware_in_loop_test.cpp)
