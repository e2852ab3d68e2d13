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

# The robot JSON reader comes with the robot model (sim/world/robot_spec.h);
# its harness appears when that header does.
if(EXISTS ${PROJECT_SOURCE_DIR}/sim/include/sim/world/robot_spec.h)
  list(APPEND LM_FUZZERS sim_robot_json_fuzz)
  set(LM_FUZZ_SEEDS_sim_robot_json_fuzz)
  foreach(dir sim/robots sim/world sim/configs)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${dir})
      list(APPEND LM_FUZZ_SEEDS_sim_robot_json_fuzz ${dir})
    endif()
  endforeach()
endif()
