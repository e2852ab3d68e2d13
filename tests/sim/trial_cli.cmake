# lmsim experiment --trial GROUP:INDEX --out DIR: one trial again, with its
# pictures, its track and its robot, so that `lmsim run` reproduces it. A joint
# robot of the robustness experiment (a drawn build, not the nominal one).
set(lm_trial_out ${CMAKE_CURRENT_BINARY_DIR}/trial_out)
add_test(NAME lmsim_experiment_trial_writes_robot_and_track
         COMMAND sh -c "rm -rf '${lm_trial_out}' && \"$0\" experiment robustness --quick \
                          --trial robustness/tuned/joint/curves15/pwm200:0 --out '${lm_trial_out}' > /dev/null \
                        && test -s '${lm_trial_out}/path.png' && grep -q '\"name\": *\"joint-' '${lm_trial_out}/robot.json' \
                        && \"$0\" run --robot '${lm_trial_out}/robot.json' --track '${lm_trial_out}/track.json' \
                             --max-time-s 2 --quiet --json | grep -q '\"robot\":\"joint-' \
                        && echo 'trial wrote robot.json and track.json; lmsim run takes them'"
                 $<TARGET_FILE:lmsim>)
set_tests_properties(lmsim_experiment_trial_writes_robot_and_track PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}"
                     TIMEOUT 300 PASS_REGULAR_EXPRESSION "lmsim run takes them")
