# Fleets (several controlled vehicles in one run): listed ids (scurve-traffic's ego and
# the scripted cut-in car), and a share of its random traffic drawn from --seed (without
# the lateral-limit check: its prefill cars are inserted at full speed in bends); each
# vehicle's files in DIR/vehicles/ID/, DIR/vehicles.csv and the fleet's summary.json
# (tests/smoke/scripts/check_fleet.py).
add_test(NAME fleet_listed_ids
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/scurve-traffic.sumocfg --ego ego,cutin --end 30 --out ${CMAKE_BINARY_DIR}/smoke/fleet-ids -- --seed 42 --no-warnings true >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_fleet.py ${CMAKE_BINARY_DIR}/smoke/fleet-ids 2")
set_tests_properties(fleet_listed_ids PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "fleet ok")
add_test(NAME fleet_penetration_scurve
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/scurve-traffic.sumocfg --ego '' --penetration 0.1 --end 30 --out ${CMAKE_BINARY_DIR}/smoke/fleet-share -- --seed 42 --no-warnings true >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_traffic.py ${CMAKE_BINARY_DIR}/smoke/fleet-share 30 && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_fleet.py ${CMAKE_BINARY_DIR}/smoke/fleet-share 3 --skip-ac")
set_tests_properties(fleet_penetration_scurve PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "fleet ok")
# The share's run also checks its traffic level (check_traffic.py, before check_fleet.py so
# that its failure leaves no "fleet ok"): traffic.csv agreeing with vehicles.csv, both
# groups in summary.json. And a study's baseline: nobody controlled, the traffic alone.
add_test(NAME fleet_traffic_alone
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/scurve-traffic.sumocfg --ego '' --penetration 0 --end 20 --out ${CMAKE_BINARY_DIR}/smoke/fleet-alone -- --seed 42 --no-warnings true >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_traffic.py ${CMAKE_BINARY_DIR}/smoke/fleet-alone 20 --alone")
set_tests_properties(fleet_traffic_alone PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "traffic ok")

# `inlane sim --seed N` (the penetration draw's seed) is SUMO's seed too unless SUMO's
# own arguments set one: the same run as `-- --seed N` (town: random traffic).
add_test(NAME sim_seed_reaches_sumo
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/town.sumocfg --seed 7 --end 15 --out ${CMAKE_BINARY_DIR}/smoke/seed-own -- --no-warnings true >/dev/null && $<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/town.sumocfg --end 15 --out ${CMAKE_BINARY_DIR}/smoke/seed-sumo -- --seed 7 --no-warnings true >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/same_physics.py ${CMAKE_BINARY_DIR}/smoke/seed-own ${CMAKE_BINARY_DIR}/smoke/seed-sumo")
set_tests_properties(sim_seed_reaches_sumo PROPERTIES LABELS "smoke;cli" TIMEOUT 300 PASS_REGULAR_EXPRESSION "same physics")

# Parallel planning (--threads): the same fleet run on 1 and 3 threads drives the same,
# vehicle by vehicle, row by row (tests/smoke/scripts/same_fleet.py); and controlled
# neighbours were predicted by their shared plans (summary.json shared_plan_predictions).
add_test(NAME fleet_threads_same
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "for n in 1 3; do $<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/scurve-traffic.sumocfg --ego '' --penetration 0.3 --end 25 --threads $n --out ${CMAKE_BINARY_DIR}/smoke/fleet-threads-$n -- --seed 42 --no-warnings true >/dev/null || exit 1; done && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/same_fleet.py ${CMAKE_BINARY_DIR}/smoke/fleet-threads-1 ${CMAKE_BINARY_DIR}/smoke/fleet-threads-3 --min-vehicles 5 && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_fleet.py ${CMAKE_BINARY_DIR}/smoke/fleet-threads-3 5 --skip-ac --shared-plans")
set_tests_properties(fleet_threads_same PROPERTIES LABELS "smoke;fleet" TIMEOUT 600 PASS_REGULAR_EXPRESSION "fleet ok")

# Guide-line rebuilds at a lane joint: on a10kw pre397 (t = 20.8 s) and pre104 (t = 97.6 s)
# are due for a rebuild just as they enter a short internal lane, pre397's a lateral jog;
# a new line that started there read 80.7 / 22.7 m/s^2 (README "Fleets", issue 14). Both
# within the lateral limit once settled (pre104 is inserted over it), no stall.
add_test(NAME fleet_jog_rebuild
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                 sh -c "$<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/a10kw.sumocfg --ego pre397,pre104 --end 100 --out ${CMAKE_BINARY_DIR}/smoke/fleet-jog -- --seed 42 --no-warnings true >/dev/null && /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_fleet.py ${CMAKE_BINARY_DIR}/smoke/fleet-jog 2 --skip-ac")
set_tests_properties(fleet_jog_rebuild PROPERTIES LABELS "smoke;fleet" TIMEOUT 300 PASS_REGULAR_EXPRESSION "fleet ok")
