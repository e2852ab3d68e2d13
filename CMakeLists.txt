cmake_minimum_required(VERSION 3.20)
project(linemaster VERSION 0.1.0 LANGUAGES C CXX)

# Two build trees from the same sources (see CMakePresets.json):
#   build/avr  - avr-g++ 5.4 for the ATmega328P: core, hal, firmware, optiboot
#   build/host - g++ for the host: core, firmware logic, sim (lmsim), tests
set(LM_AVR OFF)
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  set(LM_AVR ON)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_EXTENSIONS ON)
if(LM_AVR)
  # gnu++11, because the Arduino IDE compiles the sketch (make arduino) with
  # -std=gnu++11 and no way to change it: what builds here builds there.
  set(CMAKE_CXX_STANDARD 11)
else()
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_EXTENSIONS OFF)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Warnings are errors in both trees.
add_library(lm_warnings INTERFACE)
target_compile_options(lm_warnings INTERFACE -Wall -Wextra -Werror)

# The fuzz tree (clang, libFuzzer): only the harnesses and what they link.
# The host tree builds it in build/host/fuzz (tests/fuzz/host.cmake).
option(LM_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
if(LM_FUZZ)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_subdirectory(contract)
  add_subdirectory(tests/fuzz)
  return()
endif()

if(LM_AVR)
  include(toolchain/avr-firmware.cmake)
else()
  option(LM_SANITIZE "Build unit tests with AddressSanitizer + UBSan" ON)
  add_library(lm_sanitize INTERFACE)
  if(LM_SANITIZE)
    # -Og -g1 (after the build type's -O2 -g, so they win): the sanitized copies compile about
    # three times faster, still with file:line in every sanitizer report.
    target_compile_options(lm_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined -Og -g1)
    target_link_options(lm_sanitize INTERFACE -fsanitize=address,undefined)
  endif()
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
  endif()
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  enable_testing()
endif()

add_subdirectory(contract)
add_subdirectory(core)
add_subdirectory(firmware)
if(LM_AVR)
  add_subdirectory(hal)
  add_subdirectory(arduino)  # after every target linemaster links
  include(toolchain/optiboot.cmake OPTIONAL)
  add_subdirectory(tests/avr)
else()
  add_subdirectory(sim)
  add_subdirectory(tests)
endif()
