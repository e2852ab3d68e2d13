# contract: what the firmware, the HAL and the simulator must agree on (pins,
# state names, telemetry columns, parameter names), as dependency-free
# headers. MIT, like core/.
add_library(lm_contract INTERFACE)
target_include_directories(lm_contract INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
