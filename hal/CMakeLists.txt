# hal: register-level drivers for the ATmega328P (AVR build only).
add_library(lm_hal STATIC
  src/adc.cpp
  src/button.cpp
  src/eeprom.cpp
  src/motors.cpp
  src/system.cpp
  src/tick.cpp
  src/timebase.cpp
  src/uart.cpp
  src/ultrasonic.cpp)
target_include_directories(lm_hal PUBLIC include)
target_link_libraries(lm_hal PUBLIC lm_avr_mcu lm_contract PRIVATE lm_warnings)
