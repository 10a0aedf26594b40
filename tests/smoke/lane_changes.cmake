# SUMO's lane changes of a planner-driven car (tests/smoke/lane_change_bend): alone on a
# two-lane 270-degree right-hand bend (5 m lanes, inner lane R 27.5 m, outer R 32.5 m),
# entering it in the outer lane; sport preset, so that it drives at the outer lane's
# limit. SUMO's keepRight moved it into the inner lane at 7.4 m/s mid-bend (2.40 m/s^2
# on the lane, 2.01 on the guide line); its non-strategic changes are now held while the
# inner lane is too tight for it (sim/control/lane_change_guard.hpp). Checks: both a_c
# maxima within a_c,max (2.0, no tolerance), no collision, no stall, and SUMO still made
# the keepRight change (the users' lane-change model keeps working, only later).
add_test(NAME smoke_lane_change_inner_bend
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "/usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/check_summary.py --max-abs-ac 2.0 --max-abs-ac-lane 2.0 --no-collisions --max-stalled 0 ${CMAKE_BINARY_DIR}/smoke/lane-change-bend -- $<TARGET_FILE:inlane> sim --config ${CMAKE_CURRENT_LIST_DIR}/lane_change_bend/lc_bend.sumocfg --ego ego --preset sport --end 60 --out ${CMAKE_BINARY_DIR}/smoke/lane-change-bend -- --seed 42 --no-warnings true --lanechange-output ${CMAKE_BINARY_DIR}/smoke/lane-change-bend-lc.xml && grep -q 'id=\"ego\".*from=\"bend_1\" to=\"bend_0\".*reason=\"keepRight\"' ${CMAKE_BINARY_DIR}/smoke/lane-change-bend-lc.xml && echo 'lane change ok'")
set_tests_properties(smoke_lane_change_inner_bend PROPERTIES LABELS "smoke;fleet" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "lane change ok")
