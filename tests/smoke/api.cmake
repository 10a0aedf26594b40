# The public C++ API (sim/inlane/controller.hpp) as a user's program uses it:
#  - api_drive_scenario_uturn, api_drive_scenario_traci_uturn: examples/drive_scenario
#    (its own libsumo loop; over libtraci) drives uturn's first 20 s exactly as
#    `inlane sim` does (steps.csv and summary.json physics);
#  - api_install_package: cmake --install into a scratch prefix, examples/ built out of
#    tree against it with find_package(inlane), run, and compared with the installed CLI.
set(INLANE_API_CHECK ${CMAKE_CURRENT_LIST_DIR}/scripts/same_physics.py)
# The comparison itself: fabricated runs, each kind of difference caught, timings ignored.
add_test(NAME same_physics_self_test COMMAND /usr/bin/python3 ${INLANE_API_CHECK} --self-test)
set_tests_properties(same_physics_self_test PROPERTIES LABELS unit TIMEOUT 60)
foreach(example drive_scenario drive_scenario_traci)
  add_test(NAME api_${example}_uturn
           COMMAND ${CMAKE_COMMAND} -DEXAMPLE=$<TARGET_FILE:${example}> -DINLANE=$<TARGET_FILE:inlane>
                   -DCONFIG=${PROJECT_SOURCE_DIR}/routes/uturn.sumocfg -DEND=20
                   -DOUT=${CMAKE_BINARY_DIR}/smoke/api-${example} -DPYTHON=/usr/bin/python3
                   -DCHECK=${INLANE_API_CHECK} -DMIN_ROWS=200 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/api_example_check.cmake)
  set_tests_properties(api_${example}_uturn PROPERTIES LABELS "smoke;api" TIMEOUT 300
                       ENVIRONMENT SUMO_HOME=/usr/share/sumo SKIP_REGULAR_EXPRESSION "SKIP: localhost")
endforeach()
add_test(NAME api_install_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_BINARY_DIR}/smoke/api-install -DCONFIG=${PROJECT_SOURCE_DIR}/routes/uturn.sumocfg
                 -DEND=10 -DPYTHON=/usr/bin/python3 -DCHECK=${INLANE_API_CHECK} -DMIN_ROWS=100
                 -P ${CMAKE_CURRENT_LIST_DIR}/scripts/install_package.cmake)
set_tests_properties(api_install_package PROPERTIES LABELS "smoke;api" TIMEOUT 600
                     ENVIRONMENT SUMO_HOME=/usr/share/sumo)
