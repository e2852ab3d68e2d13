# cmake -P arduino/sketch.cmake: writes the Arduino IDE sketch of the firmware
# (docs/arduino.md). Called by arduino/CMakeLists.txt, in the folder LM_OUT, with
# -DLM_ARGS=<file> that sets
#   LM_ROOT          the source tree
#   LM_OUT           the folder that gets LineMaster/ and LineMaster.zip
#   LM_SOURCES       the .cpp files linemaster.elf is built from (absolute)
#   LM_INCLUDE_DIRS  their -I folders (absolute)
#
# The sketch is LineMaster/LineMaster.ino (arduino/LineMaster.ino: comments only),
# LineMaster/platform.local.txt (arduino/platform.local.txt) and LineMaster/src/,
# where every source and every header it includes keeps its path in the
# repository (src/core/src/pid.cpp, src/core/include/core/pid.h).
# The IDE passes no -I for a sketch's own folders, so each `#include "dir/x.h"`
# that the build resolves through an -I folder becomes the relative path to that
# file (`#include "../include/core/pid.h"`); no other byte changes. Files are
# rewritten only when their content changes, and files no longer part of the
# firmware are removed.
cmake_minimum_required(VERSION 3.20)

if(DEFINED LM_ARGS)
  include(${LM_ARGS})
endif()
foreach(v LM_ROOT LM_OUT LM_SOURCES LM_INCLUDE_DIRS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "sketch.cmake: -D${v}=... is required")
  endif()
endforeach()

set(sketch ${LM_OUT}/LineMaster)

# lm_resolve(<out> <including file> <name>): the file `#include "name"` finds,
# searched as the compiler does: the including file's folder, then the -I folders.
function(lm_resolve out from name)
  get_filename_component(here ${from} DIRECTORY)
  foreach(dir ${here} ${LM_INCLUDE_DIRS})
    if(EXISTS ${dir}/${name} AND NOT IS_DIRECTORY ${dir}/${name})
      get_filename_component(found ${dir}/${name} REALPATH)
      set(${out} ${found} PARENT_SCOPE)
      return()
    endif()
  endforeach()
  message(FATAL_ERROR "sketch.cmake: ${from}: #include \"${name}\" not found in its folder or ${LM_INCLUDE_DIRS}")
endfunction()

# lm_write_if_changed(<path> <content>): keeps the timestamp of an unchanged file.
function(lm_write_if_changed path content)
  if(EXISTS ${path})
    file(READ ${path} old)
    if(old STREQUAL content)
      return()
    endif()
  endif()
  file(WRITE ${path} "${content}")
endfunction()

# Every source, then every header they reach (breadth first).
set(queue ${LM_SOURCES})
set(done)
set(written)
while(queue)
  list(POP_FRONT queue file)
  if(file IN_LIST done)
    continue()
  endif()
  list(APPEND done ${file})
  file(RELATIVE_PATH rel ${LM_ROOT} ${file})
  if(rel MATCHES "^\\.\\./")
    message(FATAL_ERROR "sketch.cmake: ${file} is outside ${LM_ROOT}")
  endif()

  file(READ ${file} text)
  string(REGEX MATCHALL "(^|\n)[ \t]*#[ \t]*include[ \t]*\"[^\"]+\"" directives "${text}")
  foreach(d ${directives})
    string(REGEX REPLACE ".*\"([^\"]+)\"" "\\1" name "${d}")
    lm_resolve(target ${file} ${name})
    list(APPEND queue ${target})
    get_filename_component(here ${file} DIRECTORY)
    file(RELATIVE_PATH relinc ${here} ${target})
    if(NOT relinc STREQUAL name)
      string(REPLACE "#include \"${name}\"" "#include \"${relinc}\"" text "${text}")
    endif()
  endforeach()

  lm_write_if_changed(${sketch}/src/${rel} "${text}")
  list(APPEND written ${sketch}/src/${rel})
endwhile()

# Remove what is no longer part of the firmware (a renamed or deleted source).
file(GLOB_RECURSE present LIST_DIRECTORIES false ${sketch}/src/*)
foreach(f ${present})
  if(NOT f IN_LIST written)
    file(REMOVE ${f})
  endif()
endforeach()

file(READ ${LM_ROOT}/arduino/LineMaster.ino ino)
lm_write_if_changed(${sketch}/LineMaster.ino "${ino}")
# The size flags the IDE lacks (docs/arduino.md); the IDE neither compiles nor shows a .txt.
file(READ ${LM_ROOT}/arduino/platform.local.txt local)
lm_write_if_changed(${sketch}/platform.local.txt "${local}")

# The MIT part of LICENSE: the sketch is built only from MIT folders.
file(READ ${LM_ROOT}/LICENSE licence)
string(FIND "${licence}" "MIT License" mit)
if(mit LESS 0)
  message(FATAL_ERROR "sketch.cmake: no 'MIT License' in ${LM_ROOT}/LICENSE")
endif()
string(SUBSTRING "${licence}" ${mit} -1 licence)
lm_write_if_changed(${sketch}/LICENSE.txt
  "The LineMaster firmware, as an Arduino sketch: core/, hal/, firmware/ and contract/\nof the LineMaster repository, copied by `make arduino`.\n\n${licence}")

# LineMaster.zip for users with only the IDE: unzip, open LineMaster/LineMaster.ino.
# Fixed timestamps and order, so the same sources give the same zip.
list(LENGTH written n_files)
file(GLOB_RECURSE members LIST_DIRECTORIES false RELATIVE ${LM_OUT} ${sketch}/*)
list(SORT members)
file(ARCHIVE_CREATE OUTPUT ${LM_OUT}/LineMaster.zip.tmp PATHS ${members} FORMAT zip MTIME "2026-01-01")
file(RENAME ${LM_OUT}/LineMaster.zip.tmp ${LM_OUT}/LineMaster.zip)
message(STATUS "sketch: ${sketch}/LineMaster.ino (${n_files} files under src/), ${LM_OUT}/LineMaster.zip")
