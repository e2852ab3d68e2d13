# lmsim dashboard from the command line: bad arguments refused at once (exit
# 2, naming what is wrong), and the page in a real browser (browser_test.py).
set(LM_EXPECT ${PROJECT_SOURCE_DIR}/tests/sim/expect.sh)
lm_cli_test(lmsim_dashboard_no_robot 2 "say which robot: --port DEVICE .a real one., --twin or --board" dashboard)
lm_cli_test(lmsim_dashboard_two_robots 2 "--port excludes --twin" dashboard --twin --port /dev/ttyUSB0)
lm_cli_test(lmsim_dashboard_bad_listen 2 "--listen localhost: expected HOST:PORT" dashboard --twin --listen localhost)
lm_cli_test(lmsim_dashboard_bad_listen_port 2 "port '99999' is not 0..65535" dashboard --twin --listen 127.0.0.1:99999)
lm_cli_test(lmsim_dashboard_missing_port 2 "/dev/no-such-robot: cannot open .No such file" dashboard --port /dev/no-such-robot)
lm_cli_test(lmsim_dashboard_not_a_port 2 "/dev/null: not a serial port" dashboard --port /dev/null)
lm_cli_test(lmsim_dashboard_bad_speed 2 "--speed" dashboard --twin --speed 100)
lm_cli_test(lmsim_dashboard_bad_track 2 "no_such_track" dashboard --twin --track no_such_track)
lm_cli_test(lmsim_dashboard_bad_record 2 "--record /proc/nope/x.log: cannot create" dashboard --twin --record /proc/nope/x.log
            --exit-after-s 1)

# The page in headless Chromium (Debian's chromium, chromium-driver and
# python3-selenium: toolchain/install-deps.sh). Debian's python, whatever
# python3 is first on PATH, since that is where python3-selenium is.
get_filename_component(LM_AVR_BIN ${LM_FIRMWARE_ELF} DIRECTORY)
foreach(mode twin board)
  add_test(NAME lmsim_dashboard_browser_${mode}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py --lmsim $<TARGET_FILE:lmsim>
                   --avr-bin ${LM_AVR_BIN} --source ${PROJECT_SOURCE_DIR} --mode ${mode}
                   --screenshot ${CMAKE_CURRENT_BINARY_DIR}/dashboard_${mode}.png)
  set_tests_properties(lmsim_dashboard_browser_${mode} PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()
