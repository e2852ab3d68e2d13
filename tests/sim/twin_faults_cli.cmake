# (Named twin_*: the *.cmake files are included in name order, after replay_cli.cmake defines lm_cli_refuses.)
# lmsim faults: the quick matrix's JSON (every cell's keys, no unsafe cell in
# tuned), and bad arguments refused by name.
find_program(LM_PYTHON3 python3)
if(LM_PYTHON3)
  add_test(NAME lmsim_faults_quick_json
           COMMAND ${LM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/faults_check.py $<TARGET_FILE:lmsim>)
  set_tests_properties(lmsim_faults_quick_json PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 300
                       RUN_SERIAL TRUE)
endif()
lm_cli_refuses(lmsim_faults_bad_config "--config: fuzzy not in .tuned,paper." faults --config fuzzy)
lm_cli_refuses(lmsim_faults_bad_jobs "--jobs: Value 0 not in range" faults --jobs 0)
lm_cli_refuses(lmsim_faults_md_unwritable "/proc/nope/faults.md: cannot write the report there" faults --quick --md /proc/nope/faults.md)
lm_cli_refuses(lmsim_faults_cell_no_mode "motor_left has no mode 'stuck' .it has stalled, weak, slip." faults --cell motor_left:stuck:FOLLOW)
lm_cli_refuses(lmsim_faults_cell_no_unit "no unit 'wheel'" faults --cell wheel:stalled:FOLLOW)
lm_cli_refuses(lmsim_faults_cell_no_phase "no phase 'DRIVE' .expected FOLLOW or AVOID." faults --cell ir_left:off:DRIVE)
lm_cli_refuses(lmsim_faults_cell_malformed "expected UNIT:MODE:DURING" faults --cell motor_left)

# One motor cell with its run kept: a stalled wheel pivots the robot off the
# line each time SEARCH finds it; the firmware stops within 5 s and says so
# (before the line-loss rule it dithered in FOLLOW and SEARCH for ever).
set(lm_faults_runs ${CMAKE_CURRENT_BINARY_DIR}/faults_runs)
add_test(NAME lmsim_faults_stalled_wheel_stops
         COMMAND sh -c "rm -rf '${lm_faults_runs}' && \"$0\" faults --config tuned --cell motor_left:stalled:FOLLOW \
                          --runs '${lm_faults_runs}' --json --jobs 1 > '${lm_faults_runs}.json' \
                        && grep -q '\"outcome\":\"stopped\"' '${lm_faults_runs}.json' \
                        && grep -q 'line lost 5 times in 5 s' '${lm_faults_runs}.json' \
                        && grep -q '^# fault: line lost' '${lm_faults_runs}/tuned/motor_left-stalled-FOLLOW/telemetry.log' \
                        && echo 'stalled wheel: stopped, run kept'"
                 $<TARGET_FILE:lmsim>)
set_tests_properties(lmsim_faults_stalled_wheel_stops PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}"
                     TIMEOUT 300 PASS_REGULAR_EXPRESSION "stalled wheel: stopped, run kept")
