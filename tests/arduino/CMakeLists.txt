# The Arduino IDE sketch (make avr writes build/arduino/LineMaster/, docs/arduino.md):
# compiled with Debian's arduino-builder as the IDE's Verify does (as installed,
# and with arduino/platform.local.txt), judged by the IDE's size limit, and run
# in lmsim, where it must decide exactly as linemaster.elf does: the recorded
# trace with --expect-match (it matches; the tampered copy is caught), the
# example waveforms tick by tick; then uploaded with the IDE's avrdude command into
# a simulated Nano running Optiboot, where it must answer a CRLF `status`.
# Skipped (exit 77) where arduino-builder is missing.
set(LM_SKETCH_TEST ${CMAKE_CURRENT_SOURCE_DIR}/sketch_test.sh)
set(LM_SKETCH_BUILD ${CMAKE_CURRENT_BINARY_DIR}/ide)
file(GLOB LM_SKETCH_WAVEFORMS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/sim/traces/*.csv)
set(LM_SKETCH_TRACES
    ${PROJECT_SOURCE_DIR}/sim/traces/recorded_twin_run.log=0
    ${PROJECT_SOURCE_DIR}/tests/sim/data/tampered_trace.log=1
    ${LM_SKETCH_WAVEFORMS})

add_test(NAME arduino_sketch_compiles
         COMMAND ${LM_SKETCH_TEST} compile ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/build/arduino/LineMaster
                 ${LM_SKETCH_BUILD} ${LM_FIRMWARE_ELF})
set_tests_properties(arduino_sketch_compiles PROPERTIES FIXTURES_SETUP arduino_sketch SKIP_RETURN_CODE 77 TIMEOUT 600)

add_test(NAME arduino_sketch_fits_nano COMMAND ${LM_SKETCH_TEST} fits ${LM_SKETCH_BUILD})
add_test(NAME arduino_sketch_decides_as_make_build
         COMMAND ${LM_SKETCH_TEST} replay ${LM_SKETCH_BUILD} $<TARGET_FILE:lmsim> ${LM_FIRMWARE_ELF} ${LM_SKETCH_TRACES})
set_tests_properties(arduino_sketch_fits_nano arduino_sketch_decides_as_make_build PROPERTIES
                     FIXTURES_REQUIRED arduino_sketch SKIP_RETURN_CODE 77 TIMEOUT 600)

get_filename_component(lm_avr_bin ${LM_FIRMWARE_ELF} DIRECTORY)
add_test(NAME arduino_sketch_uploads
         COMMAND ${LM_SKETCH_TEST} upload ${LM_SKETCH_BUILD} $<TARGET_FILE:lmsim> ${lm_avr_bin}/optiboot_atmega328.hex)
# The simulated board is paced to wall time: it runs alone, as flash_simulated_nano does.
set_tests_properties(arduino_sketch_uploads PROPERTIES FIXTURES_REQUIRED arduino_sketch SKIP_RETURN_CODE 77
                     TIMEOUT 300 RUN_SERIAL TRUE)
