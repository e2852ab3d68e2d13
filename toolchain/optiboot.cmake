# Optiboot 4.4 for the ATmega328P (the Nano's bootloader), built from the source
# Debian's arduino-core-avr installs, read in place (GPL-2; never copied into
# this repository), into bin/optiboot_atmega328.elf and .hex. `lmsim board`
# runs it so that `make flash` can be tested end to end (docs/flashing.md).
#
# Why build it: the packaged prebuilt optiboot_atmega328.hex is 532 bytes and
# overflows the 512-byte boot section (0x7E00..0x7FFF, BOOTSZ = 256 words), so
# its tail lands past the end of flash. The flags of Optiboot's own Makefile
# (target atmega328) give 532 bytes with avr-gcc 5.4 too; two more loop flags
# (-fno-tree-scev-cprop -fno-move-loop-invariants) bring .text to 500 bytes.
# The 2-byte version word sits at 0x7FFE, so .text may use at most 510 bytes:
# the build fails above that.

set(LM_OPTIBOOT_DIR /usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot
    CACHE PATH "Optiboot source directory (Debian package arduino-core-avr)")
if(NOT EXISTS ${LM_OPTIBOOT_DIR}/optiboot.c)
  message(WARNING "optiboot: ${LM_OPTIBOOT_DIR}/optiboot.c not found (apt-get install arduino-core-avr); "
                  "no bootloader for lmsim board")
  return()
endif()

set(LM_BOOT_START 0x7e00)
set(LM_BOOT_TEXT_MAX 510)  # 512-byte boot section minus the version word at 0x7FFE

add_executable(optiboot_atmega328 ${LM_OPTIBOOT_DIR}/optiboot.c)
# Its own flags, not lm_avr_mcu's: no -ffunction-sections, no startup files.
target_compile_options(optiboot_atmega328 PRIVATE
  -mmcu=atmega328p -Os -fno-inline-small-functions -fno-split-wide-types -mrelax
  -fno-tree-scev-cprop -fno-move-loop-invariants)
target_compile_definitions(optiboot_atmega328 PRIVATE
  F_CPU=16000000L BAUD_RATE=115200 LED_START_FLASHES=3)
target_link_options(optiboot_atmega328 PRIVATE
  -mmcu=atmega328p -Wl,--section-start=.text=${LM_BOOT_START} -Wl,--section-start=.version=0x7ffe
  -Wl,--relax -Wl,--gc-sections -nostartfiles -nostdlib)

set(bin ${CMAKE_BINARY_DIR}/bin)
set_target_properties(optiboot_atmega328 PROPERTIES SUFFIX ".elf" RUNTIME_OUTPUT_DIRECTORY ${bin})
# The hex carries .version too (as Optiboot's Makefile writes it), then the size check.
add_custom_command(TARGET optiboot_atmega328 POST_BUILD
  COMMAND ${CMAKE_OBJCOPY} -j .text -j .data -j .version --set-section-flags .version=alloc,load
          -O ihex $<TARGET_FILE:optiboot_atmega328> ${bin}/optiboot_atmega328.hex
  COMMAND ${CMAKE_SOURCE_DIR}/toolchain/check-size.sh $<TARGET_FILE:optiboot_atmega328> ${LM_BOOT_TEXT_MAX} 0
  BYPRODUCTS ${bin}/optiboot_atmega328.hex
  VERBATIM)
