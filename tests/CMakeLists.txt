find_package(GTest REQUIRED)
include(GoogleTest)

# lm_unit_test(<name> <source> LIBS <libs...>): one executable per test file.
function(lm_unit_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main lm_warnings lm_sanitize)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(contract)
add_subdirectory(core)
add_subdirectory(firmware)
add_subdirectory(sim)
add_subdirectory(arduino)  # after sim: uses lmsim and LM_FIRMWARE_ELF
add_subdirectory(dashboard)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/host.cmake)
