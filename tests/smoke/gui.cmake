# `inlane sim --gui` (sim/gui/): the same run in sumo-gui under Xvfb (Debian xvfb) must
# drive exactly as the embedded one (steps.csv and summary.json physics), and its
# screenshot must show the view with the controlled vehicle: uturn to its arrival, town's
# first 20 s among its traffic.
foreach(entry uturn:40:8 town:20:15)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 scenario)
  list(GET entry 1 end_s)
  list(GET entry 2 shot_at)
  add_test(NAME gui_${scenario}_same_as_embedded
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/gui_check.py $<TARGET_FILE:inlane>
                   ${PROJECT_SOURCE_DIR}/routes/${scenario}.sumocfg ${CMAKE_BINARY_DIR}/smoke/gui-${scenario} ${end_s}
                   ${shot_at})
  set_tests_properties(gui_${scenario}_same_as_embedded PROPERTIES LABELS "smoke;gui" TIMEOUT 300
                       ENVIRONMENT SUMO_HOME=/usr/share/sumo PASS_REGULAR_EXPRESSION "same physics" SKIP_REGULAR_EXPRESSION "SKIP: localhost")
endforeach()

# --screenshot belongs to --gui: alone it is a usage error naming the option (exit 2).
add_test(NAME gui_screenshot_needs_gui
         COMMAND ${CMAKE_COMMAND} -DINLANE=$<TARGET_FILE:inlane> -DCONFIG=${PROJECT_SOURCE_DIR}/routes/uturn.sumocfg
                 -DOUT=${CMAKE_BINARY_DIR}/smoke/gui-no-gui -P ${CMAKE_CURRENT_LIST_DIR}/scripts/expect_usage_error.cmake)
set_tests_properties(gui_screenshot_needs_gui PROPERTIES LABELS "unit;cli;gui"
                     PASS_REGULAR_EXPRESSION "exit 2: inlane sim: --screenshot: needs --gui")
