# MCU flags as an INTERFACE target and a helper that turns an executable into
# .elf/.hex/.map plus a size report checked against budgets.

add_library(lm_avr_mcu INTERFACE)
# Size flags, measured on linemaster.elf (docs/size.md): link-time optimisation
# and shared prologues/epilogues (-mcall-prologues) are the big ones; then
# -finline-limit=3 (LTO pasted mid-sized functions into main: -318 B),
# -mstrict-X (-226 B), -fno-move-loop-invariants and -fno-tree-loop-ivcanon
# (-42 B each), measured one at a time on the issue-13 firmware; then
# -fno-tree-dominator-opts -fno-tree-vrp -fno-shrink-wrap (-632 B together, the
# best of 42 switches tried one at a time; `lmsim bench`: work per tick unchanged).
set(LM_AVR_SIZE_FLAGS -Os -flto -mcall-prologues -fno-inline-small-functions -mrelax
                      -finline-limit=3 -mstrict-X -fno-move-loop-invariants -fno-tree-loop-ivcanon
                      -fno-tree-switch-conversion -fno-tree-dominator-opts -fno-tree-vrp -fno-shrink-wrap)  # switch tables would live in SRAM
target_compile_options(lm_avr_mcu INTERFACE
  -mmcu=atmega328p ${LM_AVR_SIZE_FLAGS}
  -ffunction-sections -fdata-sections
  $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions -fno-rtti -fno-threadsafe-statics>)
target_compile_definitions(lm_avr_mcu INTERFACE F_CPU=16000000UL)
target_link_options(lm_avr_mcu INTERFACE -mmcu=atmega328p ${LM_AVR_SIZE_FLAGS} -Wl,--gc-sections)

# lm_avr_firmware(<target> FLASH_BUDGET <bytes> RAM_BUDGET <bytes>)
# Writes bin/<target>.elf, .hex, .map and fails the build when text+data or
# data+bss exceed the budgets (toolchain/check-size.sh prints the figures).
function(lm_avr_firmware target)
  cmake_parse_arguments(ARG "" "FLASH_BUDGET;RAM_BUDGET" "" ${ARGN})
  set(bin ${CMAKE_BINARY_DIR}/bin)
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${bin})
  target_link_options(${target} PRIVATE -Wl,-Map=${bin}/${target}.map)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:${target}> ${bin}/${target}.hex
    COMMAND ${CMAKE_SOURCE_DIR}/toolchain/check-size.sh $<TARGET_FILE:${target}>
            ${ARG_FLASH_BUDGET} ${ARG_RAM_BUDGET}
    BYPRODUCTS ${bin}/${target}.hex ${bin}/${target}.map
    VERBATIM)
endfunction()
