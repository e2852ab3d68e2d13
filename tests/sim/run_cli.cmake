# lmsim run from the command line: bad tracks, configurations and options
# (exit 2, naming the key or argument).
set(LM_RUN_BAD ${CMAKE_CURRENT_LIST_DIR}/data)
lm_cli_test(lmsim_run_bad_track_key 2 "bad_track.json: segments.1..type: expected .straight. or .arc., got .spiral." run --track ${LM_RUN_BAD}/bad_track.json)
lm_cli_test(lmsim_run_missing_track 2 "no_such_track" run --track no_such_track)
lm_cli_test(lmsim_run_bad_config 2 "bad_config.json: unknown key 'gain'" run --config ${LM_RUN_BAD}/bad_config.json)
lm_cli_test(lmsim_run_config_refused 2 "refused 'set kp 5000'" run --config ${LM_RUN_BAD}/refused_config.json)
lm_cli_test(lmsim_run_bad_pwm 2 "--pwm" run --pwm 300)
lm_cli_test(lmsim_run_bad_controller 2 "--controller" run --controller fuzzy)
lm_cli_test(lmsim_run_json_keys 0 "\"battery_runtime_h\"" run --track straight --json)
