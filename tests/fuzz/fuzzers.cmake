# The fuzz harnesses: one table for the fuzz tree that builds them
# (CMakeLists.txt here) and the host tree that runs them (host.cmake).
#   LM_FUZZERS              the harnesses, each tests/fuzz/<name>.cpp
#   LM_FUZZ_SEEDS_<name>    seed folders besides tests/fuzz/corpus/<name>/
#                           (the repository's example files; relative to the top)
set(LM_FUZZERS firmware_console_fuzz firmware_record_fuzz core_pilot_fuzz sim_track_json_fuzz sim_waveform_fuzz
               sim_telemetry_log_fuzz sim_ihex_fuzz)
set(LM_FUZZ_SEEDS_sim_track_json_fuzz sim/tracks)
set(LM_FUZZ_SEEDS_sim_waveform_fuzz sim/traces tests/sim/data)
set(LM_FUZZ_SEEDS_sim_telemetry_log_fuzz sim/traces tests/sim/data)

# The robot JSON reader (sim/world/robot_spec.h) is being added on another
# branch; its harness is to follow it.
