# Who is on the ego's path is decided by lanes, not footprints (sim/sumo/lane_relation.hpp).
# netconvert builds the hand-written nets of tests/fixtures/nets at test time (fixture
# topology_net_<name>); on two of them a vehicle stands with its footprint on the ego's
# guide line but on a road that never meets the ego's lanes (a bridge, a service road
# 2 m beside it):
#  - topology_<name>_<controller>: the ego arrives, 0 stalled seconds, no collisions;
#  - topology_<name>_geometry_only: with --lane-relations false (footprints alone) the
#    planner is held there for good: the check must report the stall or, where the ego
#    creeps on behind the phantom (overpass, since bodies lie on SUMO's back-to-front
#    chord: 143 m in 40 s against 299 m), the distance short of the 250 m every other
#    variant covers (the scenario really tests the relation).
find_program(INLANE_NETCONVERT netconvert PATHS /usr/bin)
if(NOT INLANE_NETCONVERT)
  return()
endif()
set(topology_fixtures ${PROJECT_SOURCE_DIR}/tests/fixtures/nets)
set(topology_out ${CMAKE_BINARY_DIR}/fixtures/nets)
foreach(net overpass parallel)
  set(config ${topology_out}/${net}.sumocfg)
  file(WRITE ${config}
       "<configuration><input><net-file value=\"${net}.net.xml\"/>"
       "<route-files value=\"${topology_fixtures}/${net}.rou.xml\"/></input></configuration>\n")
  add_test(NAME topology_net_${net}
           COMMAND ${INLANE_NETCONVERT} --no-turnarounds true --no-warnings
                   -n ${topology_fixtures}/${net}.nod.xml -e ${topology_fixtures}/${net}.edg.xml
                   -o ${topology_out}/${net}.net.xml)
  set_tests_properties(topology_net_${net} PROPERTIES
      LABELS "smoke;unit" FIXTURES_SETUP topology_net_${net} ENVIRONMENT SUMO_HOME=/usr/share/sumo)
  foreach(variant planner sumo geometry_only)
    set(out_dir ${CMAKE_BINARY_DIR}/smoke/topology-${net}-${variant})
    set(controller ${variant})
    set(extra)
    if(variant STREQUAL "geometry_only")
      set(controller planner)
      set(extra --lane-relations false)
    endif()
    add_test(NAME topology_${net}_${variant}
             COMMAND ${INLANE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py
                     --end 40 --max-stalled 0 --min-distance 250 --no-collisions ${out_dir}
                     -- $<TARGET_FILE:inlane> sim --config ${config} --controller ${controller} ${extra}
                        --end 40 --out ${out_dir} -- --seed ${INLANE_SUMO_SEED})
    set_tests_properties(topology_${net}_${variant} PROPERTIES
        LABELS smoke TIMEOUT 300 FIXTURES_REQUIRED topology_net_${net}
        ENVIRONMENT SUMO_HOME=/usr/share/sumo)
    if(variant STREQUAL "geometry_only")
      set_tests_properties(topology_${net}_${variant} PROPERTIES PASS_REGULAR_EXPRESSION "the ego stalled for|distance_m = [0-9.]+, expected >= 250")
    endif()
  endforeach()
endforeach()

# Liveness from rest before a bend (PlannerControllerOptions::start_ref_speed_weight):
# comfort planning used to stand 3.1 s and creep at < 0.3 m/s, 84 m in 30 s; SUMO's
# driver covers > 300 m. With the lanes' curvature in the plan (the U-turn's lane arc is
# sharper at its ends than the guide line's) the planner covers 241 m.
set(config ${topology_out}/curve-start.sumocfg)
file(WRITE ${config}
     "<configuration><input><net-file value=\"${PROJECT_SOURCE_DIR}/nets/uturn.net.xml\"/>"
     "<route-files value=\"${topology_fixtures}/curve-start.rou.xml\"/></input></configuration>\n")
set(out_dir ${CMAKE_BINARY_DIR}/smoke/liveness-curve-start)
add_test(NAME liveness_curve_start_planner
         COMMAND ${INLANE_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py
                 --end 30 --max-stalled 0 --min-distance 200 --no-collisions --max-abs-ac ${INLANE_AC_MAX_CHECK}
                 --max-abs-ac-lane ${INLANE_AC_MAX_CHECK}
                 ${out_dir}
                 -- $<TARGET_FILE:inlane> sim --config ${config} --controller planner --end 30 --out ${out_dir}
                    -- --seed ${INLANE_SUMO_SEED})
set_tests_properties(liveness_curve_start_planner PROPERTIES
    LABELS smoke TIMEOUT 300 ENVIRONMENT SUMO_HOME=/usr/share/sumo)
