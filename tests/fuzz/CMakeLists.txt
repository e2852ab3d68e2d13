# The fuzz tree (configured with -DLM_FUZZ=ON and clang, by host.cmake from the
# host tree): libFuzzer harnesses, each linking only what it fuzzes, compiled
# with AddressSanitizer, UBSan (every finding fatal) and libFuzzer's coverage.
# README.md says how to run them.
include(${CMAKE_CURRENT_LIST_DIR}/fuzzers.cmake)
set(LM_TOP ${PROJECT_SOURCE_DIR})

add_library(lm_fuzz_flags INTERFACE)
target_compile_options(lm_fuzz_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer -g -O2)
target_link_options(lm_fuzz_flags INTERFACE -fsanitize=address,undefined)

# core/ and the firmware's portable part, as the host tests build them (firmware/CMakeLists.txt),
# on the fake board of tests/firmware.
file(GLOB lm_fuzz_core_sources CONFIGURE_DEPENDS ${LM_TOP}/core/src/*.cpp)
add_library(lm_fuzz_core STATIC ${lm_fuzz_core_sources})
target_include_directories(lm_fuzz_core PUBLIC ${LM_TOP}/core/include)
target_link_libraries(lm_fuzz_core PUBLIC lm_contract lm_fuzz_flags)
target_compile_options(lm_fuzz_core PRIVATE -ffp-contract=off -fno-exceptions -fno-rtti)

file(GLOB lm_fuzz_app_sources CONFIGURE_DEPENDS ${LM_TOP}/firmware/*.cpp)
list(FILTER lm_fuzz_app_sources EXCLUDE REGEX "/(main|board_avr)\\.cpp$")
add_library(lm_fuzz_app STATIC ${lm_fuzz_app_sources} ${LM_TOP}/tests/firmware/fake_board.cpp)
target_include_directories(lm_fuzz_app PUBLIC ${LM_TOP}/firmware ${LM_TOP}/hal/include ${LM_TOP}/tests/firmware)
target_link_libraries(lm_fuzz_app PUBLIC lm_fuzz_core)

# The simulator's file readers: no simavr, no firmware.
find_package(nlohmann_json REQUIRED)
file(GLOB lm_fuzz_world_sources CONFIGURE_DEPENDS ${LM_TOP}/sim/src/world/*.cpp)
add_library(lm_fuzz_sim STATIC
  ${LM_TOP}/sim/src/error.cpp ${LM_TOP}/sim/src/suggest.cpp ${LM_TOP}/sim/src/waveform.cpp
  ${LM_TOP}/sim/src/telemetry_csv.cpp ${LM_TOP}/sim/src/trace_plan.cpp
  ${LM_TOP}/sim/src/ihex.cpp ${LM_TOP}/sim/src/ihex_write.cpp ${lm_fuzz_world_sources})
target_include_directories(lm_fuzz_sim PUBLIC ${LM_TOP}/sim/include)
target_link_libraries(lm_fuzz_sim PUBLIC nlohmann_json::nlohmann_json lm_contract lm_fuzz_flags)

set(lm_fuzz_libs_firmware_console_fuzz lm_fuzz_app)
set(lm_fuzz_libs_firmware_record_fuzz lm_fuzz_app)
set(lm_fuzz_libs_core_pilot_fuzz lm_fuzz_app)  # the parameter table, for the ranges
foreach(name ${LM_FUZZERS})
  add_executable(${name} ${name}.cpp)
  if(DEFINED lm_fuzz_libs_${name})
    target_link_libraries(${name} PRIVATE ${lm_fuzz_libs_${name}})
  else()
    target_link_libraries(${name} PRIVATE lm_fuzz_sim)
  endif()
  target_link_libraries(${name} PRIVATE lm_fuzz_flags)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Werror)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# For tests/fuzz/run.sh: one line per harness, its seed folders after its name.
set(lm_fuzz_list "")
foreach(name ${LM_FUZZERS})
  string(REPLACE ";" " " seeds "${LM_FUZZ_SEEDS_${name}}")
  string(APPEND lm_fuzz_list "${name} ${seeds}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/fuzzers.txt "${lm_fuzz_list}")
