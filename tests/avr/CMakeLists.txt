# AVR-side test programs, run in simavr by the host tests.
add_executable(core_vectors ../avr/core_vectors_avr.cpp ../vectors/core_vectors.cpp)
target_include_directories(core_vectors PRIVATE ../vectors)
target_link_libraries(core_vectors PRIVATE lm_core lm_hal lm_avr_mcu lm_warnings)
set_target_properties(core_vectors PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(core_cycles ../avr/core_cycles_avr.cpp)
target_link_libraries(core_cycles PRIVATE lm_core lm_hal lm_avr_mcu lm_warnings)
set_target_properties(core_cycles PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
