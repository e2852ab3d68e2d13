foreach(component app button_gesture cal_session commands console fuzz_findings line_reader names params record settings
                  settings_store telemetry text)
  lm_unit_test(firmware_${component}_test ${component}_test.cpp LIBS lm_app_sanitized)
  target_sources(firmware_${component}_test PRIVATE fake_board.cpp)
endforeach()
