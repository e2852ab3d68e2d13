# lmsim soak (issue 14): a few minutes of laps pass; an open track is refused.
lm_cli_test(lmsim_soak_short 0 "result +passed" soak --minutes 3)
lm_cli_test(lmsim_soak_open_track 2 "laps need a closed track" soak --track paper --minutes 1)
