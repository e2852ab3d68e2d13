# CMake toolchain file for the ATmega328P (Arduino Nano) with Debian's avr-gcc 5.4.
# It only picks the tools; MCU flags live on the INTERFACE target `lm_avr_mcu`
# (toolchain/avr-firmware.cmake).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)
set(CMAKE_C_COMPILER avr-gcc)
set(CMAKE_CXX_COMPILER avr-g++)
set(CMAKE_ASM_COMPILER avr-gcc)
# The gcc-ar/ranlib wrappers keep LTO objects usable inside static libraries.
set(CMAKE_AR avr-gcc-ar CACHE FILEPATH "avr ar (LTO aware)")
set(CMAKE_RANLIB avr-gcc-ranlib CACHE FILEPATH "avr ranlib (LTO aware)")
set(CMAKE_OBJCOPY avr-objcopy CACHE FILEPATH "avr objcopy")
set(CMAKE_SIZE avr-size CACHE FILEPATH "avr size")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
