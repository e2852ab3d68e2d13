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
