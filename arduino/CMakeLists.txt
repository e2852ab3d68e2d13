# The Arduino IDE sketch of linemaster.elf (docs/arduino.md): every `make avr`
# (and `make arduino`) writes build/arduino/LineMaster/LineMaster.ino with the
# firmware's sources under src/, and build/arduino/LineMaster.zip.
#
# What goes in is read from the build itself: the sources of linemaster and of
# every static library it links, searched for headers through those targets'
# include folders. Compile definitions other than F_CPU (which the IDE sets
# itself) cannot reach a sketch, so configuring fails if one appears.
set(LM_ARDUINO_OUT ${PROJECT_SOURCE_DIR}/build/arduino)

set(lm_sources)
set(lm_includes)
set(lm_seen)
set(lm_todo linemaster)
while(lm_todo)
  list(POP_FRONT lm_todo t)
  if(t IN_LIST lm_seen OR NOT TARGET ${t})
    continue()
  endif()
  list(APPEND lm_seen ${t})
  get_target_property(type ${t} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(dir ${t} SOURCE_DIR)
    get_target_property(srcs ${t} SOURCES)
    foreach(s ${srcs})
      get_filename_component(s ${s} ABSOLUTE BASE_DIR ${dir})
      list(APPEND lm_sources ${s})
    endforeach()
    get_target_property(libs ${t} LINK_LIBRARIES)
    get_target_property(defs ${t} COMPILE_DEFINITIONS)
  else()
    set(libs)
    set(defs)
  endif()
  get_target_property(ilibs ${t} INTERFACE_LINK_LIBRARIES)
  get_target_property(idefs ${t} INTERFACE_COMPILE_DEFINITIONS)
  get_target_property(incs ${t} INTERFACE_INCLUDE_DIRECTORIES)
  foreach(d ${defs} ${idefs})
    if(d AND NOT d MATCHES "NOTFOUND$" AND NOT d MATCHES "^F_CPU=")
      message(FATAL_ERROR "arduino/: ${t} defines ${d}; the Arduino IDE cannot pass it to the sketch")
    endif()
  endforeach()
  foreach(i ${incs})
    if(i AND NOT i MATCHES "NOTFOUND$")
      list(APPEND lm_includes ${i})
    endif()
  endforeach()
  foreach(l ${libs} ${ilibs})
    if(l AND NOT l MATCHES "NOTFOUND$")
      list(APPEND lm_todo ${l})
    endif()
  endforeach()
endwhile()
list(REMOVE_DUPLICATES lm_sources)
list(REMOVE_DUPLICATES lm_includes)

# Passed through a file: the lists are long and contain ';'.
set(lm_args ${CMAKE_CURRENT_BINARY_DIR}/sketch_args.cmake)
file(CONFIGURE OUTPUT ${lm_args} @ONLY CONTENT
  "set(LM_ROOT [[${PROJECT_SOURCE_DIR}]])\nset(LM_OUT [[${LM_ARDUINO_OUT}]])\nset(LM_SOURCES [[${lm_sources}]])\nset(LM_INCLUDE_DIRS [[${lm_includes}]])\n")

# Rebuilt when any header it may include changes (the includes folders, and the
# folders of the sources for "same folder" headers).
set(lm_globs)
foreach(d ${lm_includes})
  list(APPEND lm_globs ${d}/*.h)
endforeach()
foreach(s ${lm_sources})
  get_filename_component(d ${s} DIRECTORY)
  list(APPEND lm_globs ${d}/*.h)
endforeach()
list(REMOVE_DUPLICATES lm_globs)
file(GLOB_RECURSE lm_headers CONFIGURE_DEPENDS ${lm_globs})
set(lm_stamp ${CMAKE_CURRENT_BINARY_DIR}/sketch.stamp)
file(MAKE_DIRECTORY ${LM_ARDUINO_OUT})
add_custom_command(OUTPUT ${lm_stamp}
  COMMAND ${CMAKE_COMMAND} -DLM_ARGS=${lm_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/sketch.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${lm_stamp}
  WORKING_DIRECTORY ${LM_ARDUINO_OUT}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sketch.cmake ${CMAKE_CURRENT_SOURCE_DIR}/LineMaster.ino
          ${CMAKE_CURRENT_SOURCE_DIR}/platform.local.txt
          ${PROJECT_SOURCE_DIR}/LICENSE ${lm_args} ${lm_sources} ${lm_headers}
  COMMENT "Arduino sketch: build/arduino/LineMaster/LineMaster.ino and LineMaster.zip"
  VERBATIM)
add_custom_target(arduino_sketch ALL DEPENDS ${lm_stamp})
