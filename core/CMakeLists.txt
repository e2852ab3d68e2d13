# core: portable logic, compiled for the ATmega328P and for the host.
set(LM_CORE_SOURCES
  src/auto_cal.cpp
  src/calibration.cpp
  src/fixed_point.cpp
  src/line_estimator.cpp
  src/motor_command.cpp
  src/obstacle_fsm.cpp
  src/pid.cpp
  src/pilot.cpp
  src/relay_tune.cpp
  src/robot_model.cpp
  src/sensor_watch.cpp
  src/ultrasonic.cpp
  src/ziegler_nichols.cpp)

# lm_core_<flavour>(name): one library per flavour so host unit tests can be
# sanitized while the simulator links an optimised copy.
function(lm_add_core name)
  add_library(${name} STATIC ${LM_CORE_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include)
  target_link_libraries(${name} PUBLIC lm_contract PRIVATE lm_warnings)
  # The PID's float must round as on the AVR: no a*b+c fused into one FMA.
  target_compile_options(${name} PRIVATE -ffp-contract=off)
endfunction()

if(LM_AVR)
  lm_add_core(lm_core)
  target_link_libraries(lm_core PUBLIC lm_avr_mcu)
else()
  lm_add_core(lm_core)
  lm_add_core(lm_core_sanitized)
  target_link_libraries(lm_core_sanitized PUBLIC lm_sanitize)
  target_compile_options(lm_core_sanitized PRIVATE -fno-exceptions -fno-rtti)
endif()
