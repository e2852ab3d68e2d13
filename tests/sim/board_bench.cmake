# `lmsim board` as a bench: sensors, the button and the flash file (board_bench_test.sh).
add_test(NAME lmsim_board_bench
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/board_bench_test.sh $<TARGET_FILE:lmsim> ${PROJECT_SOURCE_DIR}/build/avr/bin)
set_tests_properties(lmsim_board_bench PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
