# `make flash` end to end: the real avrdude writes and verifies the real
# linemaster.hex into a simulated Nano running the real Optiboot (lmsim board),
# then the flashed firmware answers on the same port (docs/flashing.md).
# Skipped (exit 77) where avrdude is not installed.
add_test(NAME flash_simulated_nano
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flash_test.sh $<TARGET_FILE:lmsim> ${PROJECT_SOURCE_DIR}
                 ${PROJECT_SOURCE_DIR}/build/avr/bin)
# Pacing needs the simulation to run faster than wall time; every sim test at
# once on a small host could starve it, so it runs alone.
set_tests_properties(flash_simulated_nano PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
