# lmsim replay from the command line: the shipped examples, the recorded-format
# trace, and every kind of bad input (exit 2, file:line:column).
set(LM_EXPECT ${CMAKE_CURRENT_LIST_DIR}/expect.sh)
set(LM_TRACES ${PROJECT_SOURCE_DIR}/sim/traces)
set(LM_BAD ${CMAKE_CURRENT_LIST_DIR}/data)

function(lm_cli_test name code regex)
  add_test(NAME ${name} COMMAND ${LM_EXPECT} ${code} ${regex} $<TARGET_FILE:lmsim> ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 120)
endfunction()

# A hostile input, refused (exit 2) with its file and line within a second
# (3 s here, for a loaded machine: each takes well under 0.5 s).
set(LM_HOSTILE ${CMAKE_CURRENT_BINARY_DIR}/hostile)
function(lm_hostile_file name text)
  file(WRITE ${LM_HOSTILE}/${name} "${text}")
endfunction()
function(lm_cli_refuses name regex)
  add_test(NAME ${name} COMMAND ${LM_EXPECT} 2 ${regex} $<TARGET_FILE:lmsim> ${ARGN})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF};EXPECT_MAX_S=3" TIMEOUT 60)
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

# issue 14, "lmsim crashes or never ends on bad files": each one refused up front.
set(lm_log_head "OK stream on\n# samples=5\n")
set(lm_log_rows "t_ms,raw_l,raw_r,filt_l,filt_r,echo_us,dist_mm,state,seen,err,u,pwm_l,pwm_r,dir\n1201,347,143,347,143,-,none,IDLE,1,151,0,0,0,CC\n1251,347,143,347,143,-,none,IDLE,1,151,0,0,0,CC\n")
foreach(v zero:0 abc:abc empty: huge:99999999999999999999 negative:-1)
  string(REPLACE ":" ";" kv ${v})
  list(GET kv 0 k)
  list(LENGTH kv n)
  set(value "")
  if(n GREATER 1)
    list(GET kv 1 value)
  endif()
  lm_hostile_file(tick_${k}.log "${lm_log_head}# tick_ms=${value}\n${lm_log_rows}")
  lm_cli_refuses(lmsim_replay_hostile_tick_${k} "tick_${k}.log:3: # tick_ms=${value}: expected the tick period in ms"
                 replay ${LM_HOSTILE}/tick_${k}.log)
endforeach()
lm_hostile_file(tick_refused.log "${lm_log_head}# tick_ms=5\n${lm_log_rows}")
lm_cli_refuses(lmsim_replay_hostile_tick_refused "tick_refused.log:3: # tick_ms=5: the firmware refuses it: ERR out of range"
               replay ${LM_HOSTILE}/tick_refused.log)
lm_hostile_file(late_row.log "${lm_log_head}# tick_ms=50\n${lm_log_rows}4294967295,347,143,347,143,-,none,IDLE,1,151,0,0,0,CC\n")
lm_cli_refuses(lmsim_replay_hostile_late_row "late_row.log:7:1: t_ms 4294967295 is .* a replay covers at most 3600000 ms"
               replay ${LM_HOSTILE}/late_row.log)
lm_hostile_file(late_row.csv "t_ms,ir_left_mv,ir_right_mv,distance_cm\n0,700,700,none\n1e9,700,700,none\n")
lm_cli_refuses(lmsim_replay_hostile_tail "--tail-ms: Value 3600001 not in range" replay ${LM_TRACES}/steer.csv
               --tail-ms 3600001)
lm_cli_refuses(lmsim_replay_hostile_late_waveform_row "late_row.csv:3:1: t_ms 1e9 is outside 0..3600000"
               replay ${LM_HOSTILE}/late_row.csv)

# issue 15: what the Arduino IDE's Serial Monitor saves ("HH:MM:SS.mmm -> "),
# with a row the firmware dropped: one gap, the rest compared and matching.
lm_cli_test(lmsim_replay_serial_monitor_log_with_a_drop 0 "0 differ. 1 row missing from the recording"
            replay ${LM_BAD}/serial_monitor_drop.log --expect-match)
lm_cli_test(lmsim_replay_log_without_dump_warns 0 "warning: the log has no parameter dump"
            replay ${LM_BAD}/trace_without_dump.log)
