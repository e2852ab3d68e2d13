# sim: host-only simulator (GPL-3, links libsimavr; see LICENSE and sim/COPYING).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
find_library(LM_LIBELF elf REQUIRED)

set(LM_SIM_SOURCES
  src/board.cpp
  src/error.cpp
  src/ihex.cpp
  src/mcu.cpp
  src/parts/busy_pin.cpp
  src/parts/hcsr04.cpp
  src/parts/ir_sensors.cpp
  src/parts/l298n.cpp
  src/parts/uart_link.cpp
  src/telemetry_csv.cpp
  src/waveform.cpp)

function(lm_add_sim name app core)
  add_library(${name} STATIC ${LM_SIM_SOURCES})
  target_include_directories(${name} PUBLIC include)
  target_link_libraries(${name} PUBLIC PkgConfig::SIMAVR ${LM_LIBELF} ${app} ${core} PRIVATE lm_warnings)
endfunction()

lm_add_sim(lm_sim lm_app lm_core)
target_compile_options(lm_sim PRIVATE -O2)
lm_add_sim(lm_sim_sanitized lm_app_sanitized lm_core_sanitized)
target_link_libraries(lm_sim_sanitized PUBLIC lm_sanitize)
