# lmsim replay from the command line: the shipped examples, the recorded-format
# trace, and every kind of bad input (exit 2, file:line:column).
set(LM_EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.sh)
set(LM_TRACES ${PROJECT_SOURCE_DIR}/sim/traces)
set(LM_BAD ${CMAKE_CURRENT_LIST_DIR}/data)

function(lm_cli_test name code regex)
  add_test(NAME ${name} COMMAND ${LM_EXPECT} ${code} ${regex} $<TARGET_FILE:lmsim> ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 120)
endfunction()

file(GLOB LM_EXAMPLE_WAVEFORMS ${LM_TRACES}/*.csv)
foreach(w ${LM_EXAMPLE_WAVEFORMS})
  get_filename_component(stem ${w} NAME_WE)
  lm_cli_test(lmsim_replay_example_${stem} 0 "^t_ms,state,pwm_l,pwm_r,dir" replay ${w})
endforeach()
lm_cli_test(lmsim_replay_recorded_trace_matches 0 "0 differ" replay ${LM_TRACES}/recorded_twin_run.log --expect-match)
lm_cli_test(lmsim_replay_tampered_trace_diverges 1 "first divergence at t=" replay ${LM_BAD}/tampered_trace.log --expect-match)

lm_cli_test(lmsim_replay_bad_unknown_column 2 "bad_unknown_column.csv:1:41: unknown column 'speed'" replay ${LM_BAD}/bad_unknown_column.csv)
lm_cli_test(lmsim_replay_bad_not_a_number 2 "bad_not_a_number.csv:4:5: ir_left_mv '7x0' is not a number" replay ${LM_BAD}/bad_not_a_number.csv)
lm_cli_test(lmsim_replay_bad_time_backwards 2 "bad_time_backwards.csv:4:1: time goes backwards" replay ${LM_BAD}/bad_time_backwards.csv)
lm_cli_test(lmsim_replay_bad_truncated 2 "bad_truncated.csv:3:12: truncated line" replay ${LM_BAD}/bad_truncated.csv)
lm_cli_test(lmsim_replay_bad_trace_truncated 2 "bad_trace_truncated.log:7:1: expected 14 fields, found 6" replay ${LM_BAD}/bad_trace_truncated.log)
lm_cli_test(lmsim_replay_bad_trace_missing_column 2 "bad_trace_missing_column.log:2: the telemetry header lacks the column 'state'"
            replay ${LM_BAD}/bad_trace_missing_column.log)
lm_cli_test(lmsim_replay_bad_trace_value 2 "bad_trace_value.log:3:3: '2000' is not an ADC count" replay ${LM_BAD}/bad_trace_value.log)
lm_cli_test(lmsim_replay_missing_file 2 "File does not exist" replay ${LM_BAD}/no_such_file.csv)
lm_cli_test(lmsim_replay_missing_elf 2 "firmware not found" replay ${LM_TRACES}/steer.csv --elf ${LM_BAD}/no_such.elf)
lm_cli_test(lmsim_replay_not_avr_elf 2 "not the AVR [(]83[)]" replay ${LM_TRACES}/steer.csv --elf $<TARGET_FILE:lmsim>)
lm_cli_test(lmsim_replay_not_elf 2 "not an ELF file" replay ${LM_TRACES}/steer.csv --elf ${LM_BAD}/bad_truncated.csv)
lm_cli_test(lmsim_bad_option 2 "tail-ms" replay ${LM_TRACES}/steer.csv --tail-ms -5)
