# Fleet safety at junctions and merges (issue 14; README "Fleets").
# A U-turner standing at its internal wait point with its body across the ego's left turn
# (osm-town 1560223636, tests/reliability/junction_uturn/uturn_blocker.rou.xml; the same
# defect as a10kw's 21432419, where town45 stands from t = 155 s): the planner-driven ego
# bounds its plan by it, waits before the junction at rest, and turns after it: no
# collision record with it in SUMO's collision output, and it arrives (before the fix:
# 13 records from t = 13.6 s, at 4 m/s).
add_test(NAME smoke_junction_blocker
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_uturn/uturn_blocker.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/junction-blocker -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-blocker-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-blocker ${CMAKE_BINARY_DIR}/smoke/junction-blocker-collisions.xml ego --arrived")
set_tests_properties(smoke_junction_blocker PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# Waiting at a merge for a slow car with priority (a10kw: town27, 4.7 m before its merge,
# for town26, 17 m and 5.8 s away at 2.9 m/s, t = 93.6-95.8 s): SUMO's junction model
# holds the ego there too (a plan that went was kept at rest), so it is no stall
# (sim/io/stall_log.hpp: a priority foe arriving before the ego could clear the merge
# from rest). Before: 2.3 stalled seconds, "town26 merge enters_ahead".
add_test(NAME smoke_merge_priority_wait
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/a10kw.sumocfg --ego town26,town27 --end 100 --out ${CMAKE_BINARY_DIR}/smoke/merge-wait -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/merge-wait-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/merge-wait ${CMAKE_BINARY_DIR}/smoke/merge-wait-collisions.xml town26,town27")
set_tests_properties(smoke_merge_priority_wait PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# A left-turner standing at its internal wait point with its front corner 0.15 m into the
# straight lane it yields to (osm-town's cluster_1704693650_..., link 18 across link 7:
# 4 of the soak's 5 collision pairs with planner-driven vehicles; SUMO's own drivers run
# into it too). The guide line runs 0.2 m off that lane's centre line there, so the car
# was outside the line's corridor ("never in corridor") while SUMO, checking on the
# lanes, found the planner-driven ego in it. The corridor for a crossing car is widened by
# the lanes' offset from the guide line (planner_controller.cpp): the ego waits, the
# left-turner turns, the ego arrives. Before: 4 collision records ego/lt from t = 24.0 s.
add_test(NAME smoke_junction_waitpoint
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_waitpoint/waitpoint.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-collisions.xml ego --arrived")
set_tests_properties(smoke_junction_waitpoint PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# At a red light SUMO holds a car jmStoplineGap (1 m) before the stop line: the planner
# rests there too (planner_controller.hpp stop_margin_m), so SUMO never drives another
# speed than commanded while the ego stops and waits (before, resting 0.2 m before the
# line: the plan crept on at cm/s, SUMO braked it to 0 from 0.2 m/s in one step, 2
# clipped steps and a 39 m/s³ jerk here; osm-town sport commanded 0.03 m/s for 92 s at
# joinedS_2). tests/reliability/red_light.
add_test(NAME smoke_red_light_rest
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/red_light/red_light.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/red-light -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/red-light-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/red-light ${CMAKE_BINARY_DIR}/smoke/red-light-collisions.xml ego --arrived --max-clipped 0")
set_tests_properties(smoke_red_light_rest PROPERTIES LABELS "smoke" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# The same junction with lt reaching its wait point as the ego reaches the junction: lt
# gives way to the ego, but where SUMO makes it wait its body is in the ego's lane. It is
# predicted to wait there (planner_controller.cpp wait_point_ahead) as an obstacle rather
# than ignored as a car that gives way, so the ego waits before the junction, lt turns,
# the ego arrives. Before: the ego entered, stopped behind lt inside the junction, and each
# waited for the other to the end of the run (90 s; the soak's soak664 and soak698).
add_test(NAME smoke_junction_waitpoint_arrive
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_waitpoint/arrive.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-arrive -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-arrive-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-arrive ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-arrive-collisions.xml ego --arrived")
set_tests_properties(smoke_junction_waitpoint_arrive PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# The same junction with the ego and lt both waiting at red lines and moving off at the
# same green (tests/reliability/junction_waitpoint/green.*): lt reaches its wait point in
# the ego's lane about 4 s later. The plan from rest reached that bound only at the
# horizon's end, still moving, so it neither rested inside (stands_inside) nor was held:
# the ego entered and stood 13.5 m inside behind lt, which waited for it, to the end of
# the run (the soak's soak664 behind soak698, then run into by SUMO's left-turners). A
# plan that ends short of a still bound inside the junction now waits at the line
# (keep_clear.hpp ends_held_inside): lt turns, the ego arrives.
add_test(NAME smoke_junction_waitpoint_green
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_waitpoint/green.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-collisions.xml ego --arrived")
set_tests_properties(smoke_junction_waitpoint_green PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# No keep-clear hold at a junction without foes (tests/reliability/diverge_queue): b
# stands on a10kw's exit ramp with its rear 7 m behind the diverge 9671124, room for all
# but the ego's rear. The planner held the ego 0.2 m before the diverge, 10 m behind b:
# 13.1 stalled seconds here (a10kw P = 0.1: pre829, 40 s). SUMO's drivers drive in
# behind b (junction blocking is for links with foes); the ego now does too.
add_test(NAME smoke_diverge_queue
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/diverge_queue/diverge_queue.sumocfg --out ${CMAKE_BINARY_DIR}/smoke/diverge-queue -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/diverge-queue-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/diverge-queue ${CMAKE_BINARY_DIR}/smoke/diverge-queue-collisions.xml ego --arrived")
set_tests_properties(smoke_diverge_queue PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
# A U-turner reaching its wait point in the ego's path as the ego nears the junction,
# both links minor (tests/reliability/junction_uturn/uturn_minor.rou.xml, osm-town
# 1560223962): the right of way by link priorities is Unknown, so u was predicted to
# drive through until it stood; the ego, already inside, braked to a stop behind it and
# each waited for the other to the end of the run (the soak's soak464). A car whose wait
# point's internal junction lists the ego's lane among its foes is now predicted to wait
# there (planner_controller.cpp waits_for_ego_at): the ego waits before the junction, u
# turns, the ego arrives. Both solvers (the soak plans with stagewise).
foreach(solver ipopt stagewise)
  add_test(NAME smoke_junction_uturn_minor_${solver}
           COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                   sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_uturn/uturn_minor.sumocfg --solver ${solver} --out ${CMAKE_BINARY_DIR}/smoke/junction-uturn-minor-${solver} -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-uturn-minor-${solver}-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-uturn-minor-${solver} ${CMAKE_BINARY_DIR}/smoke/junction-uturn-minor-${solver}-collisions.xml ego --arrived")
  set_tests_properties(smoke_junction_uturn_minor_${solver} PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
endforeach()
# The same with U-turners into the ego's exit (tests/reliability/junction_waitpoint/
# green_uturn.rou.xml, link 19): they merge into the ego's lane after their wait point, so
# they were predicted to drive on and the ego stood behind the first inside the junction
# to the end of the run (the soak's soak664 behind soak722). The wait-point rule now
# covers a car that merges (planner_controller.cpp): the ego waits at its line, arrives.
add_test(NAME smoke_junction_waitpoint_green_uturn
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/tests/reliability/junction_waitpoint/green_uturn.sumocfg --solver stagewise --out ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-uturn -- --seed 42 --no-warnings true --collision-output ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-uturn-collisions.xml >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_vehicle.py ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-uturn ${CMAKE_BINARY_DIR}/smoke/junction-waitpoint-green-uturn-collisions.xml ego --arrived")
set_tests_properties(smoke_junction_waitpoint_green_uturn PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "vehicles ok")
