# Scenario checks (included by tests/CMakeLists.txt).
#  - scenario_<name>_ego_arrives (label unit): plain SUMO runs routes/<name>.sumocfg
#    without errors; the ego departs by t = 1 s and arrives.
#  - smoke_<name>_<controller> (label smoke): one `inlane sim` run plus
#    tests/smoke/check_summary.py on its summary.json / steps.csv. Planner runs must be
#    collision-free with |ac| <= a_c,max + 0.05 on the guide line and on the
#    lane shapes (ac_lane); the SUMO baseline on uturn must exceed
#    a_c,max; uturn-stop must stop at s = 130 m, signal must get past the light once it
#    is green, uturn-lead and scurve-traffic must come close to their traffic. Every run,
#    both controllers: 0 stalled seconds (standing with nothing to wait for, stalls.csv).
#    End times are short so that the whole smoke suite takes a few minutes.
set(INLANE_PYTHON /usr/bin/python3)
set(INLANE_SUMO_SEED 42)
# a_c,max of the planner presets, and the smoke bound a_c,max + 0.05 (cmake has no float math).
set(INLANE_AC_MAX 2.0)
set(INLANE_AC_MAX_CHECK 2.05)

find_program(INLANE_SUMO_BINARY sumo PATHS /usr/bin)

# The committed random traffic is what routes/generate_traffic.sh makes on the current nets.
add_test(NAME traffic_matches_nets COMMAND ${PROJECT_SOURCE_DIR}/routes/generate_traffic.sh --check)
set_tests_properties(traffic_matches_nets PROPERTIES LABELS unit TIMEOUT 300)

# The checker itself: fabricated runs, a good one passes and every defect is caught.
add_test(NAME check_summary_self_test
         COMMAND ${INLANE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py --self-test)
set_tests_properties(check_summary_self_test PROPERTIES LABELS unit TIMEOUT 60)

# name and smoke end time in seconds (long enough for the scenario's key event).
set(INLANE_SCENARIOS
    uturn:20
    uturn-stop:40
    uturn-lead:25
    signal:60
    mountain:60
    scurve-traffic:40
    town:60
    osm-town:90
    braunschweig:90
    a10kw:90
    spreewaldring:90)
# The real-world scenarios (osm-town, braunschweig, a10kw, spreewaldring) run on nets and
# traffic that nets/CMakeLists.txt copies and generates at build time (target
# sumo_tools_scenarios); their configs are committed, so they are always listed here.
# In the 90 s smoke window the ego gets well along its route (summary distance_m at 90 s,
# SUMO alone / the planner, default preset, at 06a162b): osm-town 517 / 288 m, past its
# first signal and -90 deg turn (s = 159 m); braunschweig 647 / 508 m, past its first
# junction turns; a10kw 1189 / 937 m, most of the 960 m of motorway; spreewaldring
# 2174 m / 39 m: the planner stops at s = 39 m on a free track (t = 21.6 s) and does
# not move again (issue 11, liveness), so this check fails until that is fixed.
set(INLANE_TASK_CHECKS_osm-town --min-distance 200)
set(INLANE_TASK_CHECKS_braunschweig --min-distance 400)
set(INLANE_TASK_CHECKS_a10kw --min-distance 800)
set(INLANE_TASK_CHECKS_spreewaldring --min-distance 1000)
# SUMO alone needs longer to run them to their end (thousands of vehicles), and so does
# the town (2450 vehicles: 120 s timed out on a loaded 2-core machine).
foreach(scenario town osm-town braunschweig a10kw spreewaldring)
  set(INLANE_ARRIVES_TIMEOUT_${scenario} 300)
endforeach()
# What the scenario's task means, checked for both controllers:
# uturn-stop: at rest at lane uturn_0 pos 130 m, i.e. (20, 20): the return straight begins
# at s = 59.29 + 10 pi = 90.71 m at x = 59.29 m and runs west at y = 20 m.
set(INLANE_TASK_CHECKS_uturn-stop --stops-near 20,20)
# signal: past the stop line (s = 291 m) by the end: it waited for red, then went on green.
set(INLANE_TASK_CHECKS_signal --min-distance 300)
# uturn-lead, scurve-traffic: the ego really followed the slow lead / met the cut-ins (a
# leader closer than this, bumper to bumper; SUMO alone: 5.4 m and 13.3 m).
set(INLANE_TASK_CHECKS_uturn-lead --max-min-gap 20)
set(INLANE_TASK_CHECKS_scurve-traffic --max-min-gap 40)

foreach(entry ${INLANE_SCENARIOS})
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 scenario)
  list(GET entry 1 end_s)
  set(config ${PROJECT_SOURCE_DIR}/routes/${scenario}.sumocfg)
  if(NOT EXISTS ${config})
    continue()
  endif()

  set(arrives_timeout 120)
  if(DEFINED INLANE_ARRIVES_TIMEOUT_${scenario})
    set(arrives_timeout ${INLANE_ARRIVES_TIMEOUT_${scenario}})
  endif()
  if(INLANE_SUMO_BINARY)
    # SUMO alone, to the config's end: the scenario runs without error, the ego departs by
    # t = 1 s and arrives at the end of its route (its tripinfo; unfinished trips would be
    # written with arrival="-1.00").
    add_test(NAME scenario_${scenario}_ego_arrives
             COMMAND ${INLANE_SUMO_BINARY} -c ${config} --seed ${INLANE_SUMO_SEED}
                     --no-step-log --no-warnings --tripinfo-output /dev/stdout
                     --tripinfo-output.write-unfinished true)
    set_tests_properties(scenario_${scenario}_ego_arrives PROPERTIES
        LABELS "unit;scenario" TIMEOUT ${arrives_timeout}
        ENVIRONMENT SUMO_HOME=/usr/share/sumo
        PASS_REGULAR_EXPRESSION "<tripinfo id=\"ego\" depart=\"(0\\.[0-9]+|1\\.00)\"[^>]* arrival=\"[0-9]"
        FAIL_REGULAR_EXPRESSION "Error:")
  endif()

  foreach(controller planner sumo)
    set(test_name smoke_${scenario}_${controller})
    set(out_dir ${CMAKE_BINARY_DIR}/smoke/${scenario}-${controller})
    set(checks --end ${end_s} --max-stalled 0 ${INLANE_TASK_CHECKS_${scenario}})
    if(controller STREQUAL "planner")
      list(APPEND checks --no-collisions --max-abs-ac ${INLANE_AC_MAX_CHECK}
                         --max-abs-ac-lane ${INLANE_AC_MAX_CHECK})
    elseif(scenario STREQUAL "uturn")
      list(APPEND checks --exceeds-ac ${INLANE_AC_MAX})
    endif()
    add_test(NAME ${test_name}
             COMMAND ${INLANE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py
                     ${checks} ${out_dir}
                     -- $<TARGET_FILE:inlane> sim --config ${config}
                        --controller ${controller} --end ${end_s} --out ${out_dir}
                        -- --seed ${INLANE_SUMO_SEED})
    set_tests_properties(${test_name} PROPERTIES
        LABELS smoke TIMEOUT 600
        ENVIRONMENT SUMO_HOME=/usr/share/sumo)
  endforeach()
endforeach()
