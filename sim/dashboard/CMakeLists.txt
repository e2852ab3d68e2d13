# lmsim dashboard's library (GPL-3 with the rest of sim/): the session, the
# robot links, the web server (cpp-httplib, Debian's libcpp-httplib-dev) and
# the page, whose files (web/, with uPlot vendored from npm, MIT) are compiled
# in by embed_assets.cmake.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

file(GLOB_RECURSE LM_DASHBOARD_WEB CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(LM_DASHBOARD_ASSETS ${CMAKE_CURRENT_BINARY_DIR}/assets_embedded.cpp)
add_custom_command(
  OUTPUT ${LM_DASHBOARD_ASSETS}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web -DOUT=${LM_DASHBOARD_ASSETS} -P
          ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${LM_DASHBOARD_WEB} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the dashboard's page")

file(GLOB LM_DASHBOARD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lm_dashboard STATIC ${LM_DASHBOARD_SOURCES} ${LM_DASHBOARD_ASSETS})
target_include_directories(lm_dashboard PUBLIC include)
target_link_libraries(lm_dashboard PUBLIC lm_sim PkgConfig::HTTPLIB Threads::Threads PRIVATE lm_warnings)
target_compile_options(lm_dashboard PRIVATE -O2)
