# firmware: the application logic (portable, host-tested) and, on the AVR, the
# executable that wires it to the hal.
set(LM_APP_SOURCES app.cpp button_gesture.cpp cal_session.cpp commands.cpp console.cpp line_reader.cpp names.cpp
                   params.cpp record.cpp settings.cpp settings_store.cpp telemetry.cpp text.cpp)

# hal/progmem.h is the only hal header the portable firmware code uses.
add_library(lm_progmem INTERFACE)
target_include_directories(lm_progmem INTERFACE ${PROJECT_SOURCE_DIR}/hal/include)

if(LM_AVR)
  add_library(lm_app STATIC ${LM_APP_SOURCES})
  target_include_directories(lm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lm_app PUBLIC lm_core lm_progmem lm_avr_mcu PRIVATE lm_warnings)

  add_executable(linemaster main.cpp board_avr.cpp)
  target_link_libraries(linemaster PRIVATE lm_app lm_hal lm_avr_mcu lm_warnings)
  lm_avr_firmware(linemaster FLASH_BUDGET 30720 RAM_BUDGET 512)  # docs/size.md

  # The same firmware with another tuned default (obstacle_mm 300, not 250): the
  # simulator's tests run it to check that lmsim reports what the ELF under test
  # does, not what the source tree says.
  add_library(lm_app_variant STATIC ${LM_APP_SOURCES})
  target_include_directories(lm_app_variant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(lm_app_variant PRIVATE LM_TUNED_OBSTACLE_MM=300)
  target_link_libraries(lm_app_variant PUBLIC lm_core lm_progmem lm_avr_mcu PRIVATE lm_warnings)
  add_executable(linemaster_variant main.cpp board_avr.cpp)
  target_link_libraries(linemaster_variant PRIVATE lm_app_variant lm_hal lm_avr_mcu lm_warnings)
  set_target_properties(linemaster_variant PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  add_library(lm_app_sanitized STATIC ${LM_APP_SOURCES})
  target_include_directories(lm_app_sanitized PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lm_app_sanitized PUBLIC lm_core_sanitized lm_progmem PRIVATE lm_warnings)
  # The simulator reads the record and telemetry formats with an optimised copy.
  add_library(lm_app STATIC ${LM_APP_SOURCES})
  target_include_directories(lm_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lm_app PUBLIC lm_core lm_progmem PRIVATE lm_warnings)
endif()
