foreach(component app app_button line_reader names params record telemetry text)
  lm_unit_test(firmware_${component}_test ${component}_test.cpp LIBS lm_app_sanitized)
  target_sources(firmware_${component}_test PRIVATE fake_board.cpp)
endforeach()
