# lmsim experiment all --quick: every experiment with a few trials each (about
# a minute on two cores), then experiment_check.py checks the results' shape
# and sanity (PID beats on-off in the default configuration, detection at
# 10 cm >= 40 cm, rates within range, ...) and that the report and figures
# were written.
find_program(LM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(LM_PYTHON3 python3)
if(LM_PYTHON3)
  add_test(NAME lmsim_experiment_all_quick
           COMMAND ${LM_PYTHON3} ${CMAKE_CURRENT_LIST_DIR}/experiment_check.py $<TARGET_FILE:lmsim>
                   ${CMAKE_CURRENT_BINARY_DIR}/experiment_quick)
  set_tests_properties(lmsim_experiment_all_quick PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 900
                       RUN_SERIAL TRUE)
endif()

# A single experiment or configuration with --out writes a report of what it
# has (the report once assumed Table IV with both paper and tuned was there).
add_test(NAME lmsim_experiment_partial_report
         COMMAND lmsim experiment obstacle --config paper --quick --out ${CMAKE_CURRENT_BINARY_DIR}/partial/obstacle_paper)
set_tests_properties(lmsim_experiment_partial_report PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "wrote .*obstacle_paper\\.md")
