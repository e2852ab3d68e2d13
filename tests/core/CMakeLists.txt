foreach(component
    calibration config fixed_point line_estimator median_filter motor_command
    obstacle_fsm onoff pid pilot ultrasonic ziegler_nichols
    robot_model auto_cal relay_tune sensor_watch)
  lm_unit_test(core_${component}_test ${component}_test.cpp LIBS lm_core_sanitized)
endforeach()
