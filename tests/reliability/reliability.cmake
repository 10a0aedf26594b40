# Reliability tests (issue 15): the bad-input table over every CLI input, the randomised
# planning batch (1 000 cases; the >= 100 000-case run is tests/bench/random_batch_bench).
add_executable(random_batch_test ${CMAKE_CURRENT_LIST_DIR}/random_batch_test.cpp)
target_link_libraries(random_batch_test PRIVATE inlane_planner GTest::gtest_main)
# Label reliability only (a list does not pass through gtest_discover_tests): 1 000 plans
# take a minute and a half, too slow for the sanitized unit run.
gtest_discover_tests(random_batch_test PROPERTIES LABELS reliability DISCOVERY_TIMEOUT 120)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_inputs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/bad_inputs.py $<TARGET_FILE:inlane>
                 ${CMAKE_CURRENT_BINARY_DIR}/reliability/bad_inputs --summary ${CMAKE_CURRENT_BINARY_DIR}/reliability/bad_inputs.md)
set_tests_properties(bad_inputs PROPERTIES LABELS "cli;reliability" TIMEOUT 900)

# A route that ends on a 0.2 m edge (the soak's soak189): the ego arrives at the end of
# its route within the step it enters that edge, and the run is complete (it was "left
# the simulation before the end of its route" with SUMO driving, exit 1).
foreach(controller sumo planner)
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/reliability/short_last_edge-${controller})
  add_test(NAME short_last_edge_${controller}
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/smoke/check_summary.py ${out_dir}
                   -- $<TARGET_FILE:inlane> sim --config ${CMAKE_CURRENT_LIST_DIR}/short_last_edge/short_last_edge.sumocfg
                      --controller ${controller} --out ${out_dir} -- --seed 42)
  set_tests_properties(short_last_edge_${controller} PROPERTIES
      LABELS "smoke;reliability" TIMEOUT 300 ENVIRONMENT SUMO_HOME=/usr/share/sumo)
endforeach()

# tools/soak.py's report from made-up run files (the hour itself is not in ctest).
add_test(NAME soak_report COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_LIST_DIR}/soak_report_test.py)
set_tests_properties(soak_report PROPERTIES LABELS "unit;reliability" TIMEOUT 60)
