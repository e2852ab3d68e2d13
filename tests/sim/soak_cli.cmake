# lmsim soak (issue 14): a few minutes of laps pass; an open track is refused.
lm_cli_test(lmsim_soak_short 0 "result +passed" soak --minutes 3)
lm_cli_test(lmsim_soak_open_track 2 "laps need a closed track" soak --track paper --minutes 1)
# --hours as the issue writes it (0.05 h = 3 min), and not together with --minutes.
lm_cli_test(lmsim_soak_hours 0 "result +passed" soak --hours 0.05)
lm_cli_refuses(lmsim_soak_hours_and_minutes "excludes --(hours|minutes)" soak --hours 1 --minutes 60)
