# The dashboard (sim/dashboard): unit tests, one per source file they test,
# and the browser test (headless Chromium through Selenium) against
# `lmsim dashboard --twin` and `--board`.
function(lm_dashboard_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lm_dashboard GTest::gtest GTest::gtest_main lm_warnings)
  target_link_libraries(${name} PRIVATE util)  # openpty
  target_compile_definitions(${name} PRIVATE LM_FIRMWARE_ELF="${LM_FIRMWARE_ELF}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

file(GLOB LM_DASHBOARD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${LM_DASHBOARD_TESTS})
  get_filename_component(stem ${src} NAME_WE)
  lm_dashboard_test(dashboard_${stem} ${src})
endforeach()

include(${CMAKE_CURRENT_SOURCE_DIR}/dashboard_cli.cmake)
