# --robot FILE.json on lmsim run, experiment and tune: the shipped robots run
# the paper track (each under a minute), bad robot files exit 2 naming
# the file and the key. Then `lmsim experiment robustness --quick` with its
# report, and a sharded run (GNU parallel, two shards) whose merge must equal
# the unsharded run's records and results.
set(LM_ROBOTS ${PROJECT_SOURCE_DIR}/sim/robots)
set(LM_ROBOT_BAD ${CMAKE_CURRENT_LIST_DIR}/data)
# The run ends (completed or not: what the firmware achieves on each robot is
# measured by the robustness experiment) and reports the robot it drove.
foreach(robot weak-left-motor wide-track tired-battery)
  lm_cli_test(lmsim_run_robot_${robot} 0 "robot +${robot} \\(" run --robot ${LM_ROBOTS}/${robot}.json
              --track paper --pwm 200)
  set_tests_properties(lmsim_run_robot_${robot} PROPERTIES TIMEOUT 60)
endforeach()
lm_cli_test(lmsim_run_robot_json 0 "\"robot\":\"wide-track\"" run --robot ${LM_ROBOTS}/wide-track.json --track straight
            --json)
lm_cli_test(lmsim_run_robot_unknown_key 2 "bad_robot_key.json: unknown key 'wheelbase_cm'" run
            --robot ${LM_ROBOT_BAD}/bad_robot_key.json)
lm_cli_test(lmsim_run_robot_not_json 2 "bad_robot_not_json.json: not valid JSON at line 2, column 19" run
            --robot ${LM_ROBOT_BAD}/bad_robot_not_json.json)
lm_cli_test(lmsim_experiment_robot_out_of_range 2 "bad_robot_range.json: motor_gain.left: expected a number in \\(0, 5\\], got 0"
            experiment tracking --quick --robot ${LM_ROBOT_BAD}/bad_robot_range.json)
lm_cli_test(lmsim_tune_robot_missing 2 "no_such_robot.json" tune --quick --robot no_such_robot.json)
lm_cli_test(lmsim_experiment_bad_shard 2 "--shard: expected K/N with 1 <= K <= N" experiment robustness --quick
            --shard 3/2 --json)
lm_cli_test(lmsim_experiment_shard_nowhere 2 "--shard: give --out DIR" experiment robustness --quick --shard 1/2)

add_test(NAME lmsim_experiment_robustness_quick
         COMMAND lmsim experiment robustness --quick --out ${CMAKE_CURRENT_BINARY_DIR}/robustness_quick/results)
set_tests_properties(lmsim_experiment_robustness_quick PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}"
                     TIMEOUT 90 PASS_REGULAR_EXPRESSION "wrote .*robustness_quick/results\\.md")

find_program(LM_PARALLEL parallel)
if(LM_PYTHON3 AND LM_PARALLEL)
  add_test(NAME lmsim_experiment_shards_merge
           COMMAND sh ${CMAKE_CURRENT_LIST_DIR}/shard_merge_test.sh $<TARGET_FILE:lmsim> ${LM_PARALLEL}
                   ${CMAKE_CURRENT_BINARY_DIR}/shards)
  set_tests_properties(lmsim_experiment_shards_merge PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}" TIMEOUT 180)
endif()
