# lmsim tune --out DIR (issue 15): everything goes inside DIR, the report too
# (it once wrote DIR.md beside the folder). The quickest tune: one trial per
# Kp on one process, about 25 s of CPU. Exit status 1 (trials that could not
# run) still writes the results.
set(lm_tune_out ${CMAKE_CURRENT_BINARY_DIR}/tune_out)
add_test(NAME lmsim_tune_out_writes_inside_the_folder
         COMMAND sh -c "rm -rf '${lm_tune_out}' && \"$0\" tune --quick --trials 1 --jobs 1 --quiet --out '${lm_tune_out}/D'; \
                        [ $? -le 1 ] && test -s '${lm_tune_out}/D/report.md' && test -s '${lm_tune_out}/D/results.json' \
                        && test ! -e '${lm_tune_out}/D.md' && grep -q 'Ziegler' '${lm_tune_out}/D/report.md' \
                        && echo 'tune wrote D/report.md and D/results.json, no D.md'"
                 $<TARGET_FILE:lmsim>)
set_tests_properties(lmsim_tune_out_writes_inside_the_folder PROPERTIES ENVIRONMENT "LMSIM_ELF=${LM_FIRMWARE_ELF}"
                     TIMEOUT 600 PASS_REGULAR_EXPRESSION "no D.md")
