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

# issue 14: hostile track files, refused up front with the key path.
function(lm_refused_track name file json regex)
  lm_hostile_file(${file} "${json}")
  lm_cli_refuses(${name} "${file}: ${regex}" run --track ${LM_HOSTILE}/${file})
endfunction()
string(REPEAT "[" 80000 lm_nested)
lm_refused_track(lmsim_run_hostile_nested_track nested.json "${lm_nested}"
                 "not valid JSON at line 1, column 33: nested more than 32 levels deep")
set(lm_seg "{\"type\": \"straight\", \"length_cm\": 100}")
lm_refused_track(lmsim_run_hostile_long_track long.json "{\"segments\": [{\"type\": \"straight\", \"length_cm\": 1e308}]}"
                 "segments.0..length_cm: expected a number <= 100000 .1 km., got 1e.308")
lm_refused_track(lmsim_run_hostile_radius radius.json
                 "{\"segments\": [{\"type\": \"arc\", \"radius_cm\": 1e300, \"angle_deg\": 90}]}"
                 "segments.0..radius_cm: expected a number <= 100000")
lm_refused_track(lmsim_run_hostile_start start.json
                 "{\"start\": {\"x_cm\": 1e300, \"y_cm\": 0, \"heading_deg\": 0}, \"segments\": [${lm_seg}]}"
                 "start.x_cm: expected a number in .-100000, 100000., got 1e.300")

# issue 15, smaller defects: each refused (or answered) at once.
lm_refused_track(lmsim_run_track_unknown_key misspelt.json "{\"line_widht_cm\": 3, \"segments\": [${lm_seg}]}"
                 "line_widht_cm: unknown key .did you mean line_width_cm..")
file(MAKE_DIRECTORY ${LM_HOSTILE}/loop)
lm_cli_refuses(lmsim_run_track_is_a_folder "loop: a folder, not a track file .built-in tracks: paper" run --track loop)
set_tests_properties(lmsim_run_track_is_a_folder PROPERTIES WORKING_DIRECTORY ${LM_HOSTILE})
lm_cli_refuses(lmsim_unknown_command_names_it "unknown command 'rn' .did you mean run.." rn --track paper)
lm_cli_refuses(lmsim_unknown_option_suggests "--trak: did you mean --track." run --trak paper)
lm_cli_refuses(lmsim_bare_prints_usage "Usage: .*SUBCOMMAND")
lm_cli_test(lmsim_version 0 "^lmsim [0-9]+[.][0-9]+[.][0-9]+$" --version)
lm_cli_refuses(lmsim_run_out_unwritable_fails_at_once "/proc/nope: cannot create the output folder" run --out /proc/nope)
lm_cli_refuses(lmsim_tune_out_unwritable_fails_at_once "/proc/nope: cannot create the output folder" tune --out /proc/nope)
