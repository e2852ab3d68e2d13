# sim: host-only simulator (GPL-3, links libsimavr; see LICENSE and sim/COPYING).
# Library sources: every src/**/*.cpp; lmsim: every tools/*.cpp (one file per
# subcommand, registered in tools/commands.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SIMAVR REQUIRED IMPORTED_TARGET simavr)
find_library(LM_LIBELF elf REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

file(GLOB_RECURSE LM_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB LM_SIM_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)

# The simulator knows the firmware by its ELF and by the contract (pins, state
# names, telemetry columns); from core/ it takes only the models it applies on
# purpose (sim/README.md), so it links no firmware/ code.
function(lm_add_sim name core)
  add_library(${name} STATIC ${LM_SIM_SOURCES})
  target_include_directories(${name} PUBLIC include)
  target_link_libraries(${name} PUBLIC PkgConfig::SIMAVR ${LM_LIBELF} nlohmann_json::nlohmann_json lm_contract ${core}
                                PRIVATE lm_warnings)
  target_compile_definitions(${name} PUBLIC LM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

lm_add_sim(lm_sim lm_core)
# Unity builds: the library's ~75 files share nlohmann/json and simavr's
# headers; compiled a dozen at a time the sim library builds about 40 % faster.
# Files that define the same file-local names as a neighbour compile on their own.
set(LM_SIM_NO_UNITY src/twin/twin.cpp src/parts/button.cpp src/parts/ir_sensors.cpp src/world/track_json.cpp src/parts/hcsr04.cpp src/world/track_spec.cpp src/parts/l298n.cpp src/experiment/report_md.cpp)
list(TRANSFORM LM_SIM_NO_UNITY PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set_source_files_properties(${LM_SIM_NO_UNITY} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
set_target_properties(lm_sim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
target_compile_options(lm_sim PRIVATE -O2)
lm_add_sim(lm_sim_sanitized lm_core_sanitized)
set_target_properties(lm_sim_sanitized PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 12)
target_link_libraries(lm_sim_sanitized PUBLIC lm_sanitize)

find_package(Threads REQUIRED)
add_subdirectory(dashboard)

add_executable(lmsim ${LM_SIM_TOOL_SOURCES})
target_include_directories(lmsim PRIVATE tools)
target_link_libraries(lmsim PRIVATE lm_sim lm_dashboard CLI11::CLI11 lm_warnings)
target_compile_options(lmsim PRIVATE -O2)
target_compile_definitions(lmsim PRIVATE LM_VERSION="${PROJECT_VERSION}")
