# One executable per unit-test file so a broken test file does not hide the others.
include(GoogleTest)
file(GLOB_RECURSE UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
foreach(test_source ${UNIT_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE inlane_sim GTest::gtest_main)
  gtest_discover_tests(${test_name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

file(GLOB BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(bench_source ${BENCHMARKS})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE inlane_sim benchmark::benchmark_main)
endforeach()

# phase_one_bench, planning_step_bench and smoother_stagewise_test read 1 km of lane shapes of SUMO's OSM
# town, extracted at build time (sumolib; nothing large is committed).
set(INLANE_SUMO_TOOLS /usr/share/sumo/tools)
set(OSM_LANES_CSV ${CMAKE_CURRENT_BINARY_DIR}/osm_1km_lanes.csv)
add_custom_command(
  OUTPUT ${OSM_LANES_CSV}
  COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo /usr/bin/python3
          ${CMAKE_CURRENT_SOURCE_DIR}/bench/osm_lane_route.py ${INLANE_SUMO_TOOLS}/game/DRT/osm.net.xml ${OSM_LANES_CSV}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/osm_lane_route.py
  COMMENT "Extracting 1 km of OSM lane shapes for phase_one_bench")
add_custom_target(osm_lanes_csv DEPENDS ${OSM_LANES_CSV})
foreach(bench_name phase_one_bench planning_step_bench smoother_stagewise_test)
  add_dependencies(${bench_name} osm_lanes_csv)
  target_compile_definitions(${bench_name} PRIVATE INLANE_OSM_LANES_CSV="${OSM_LANES_CSV}")
endforeach()

# Smoke simulations and CLI checks: each *.cmake file in smoke/ registers its own tests.
file(GLOB SMOKE_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smoke/*.cmake)
foreach(smoke_script ${SMOKE_SCRIPTS})
  include(${smoke_script})
endforeach()

# Reliability (tests/reliability): the bad-input table over the CLI, the randomised batch;
# the fuzz targets' short runs when clang and libFuzzer are here (tests/fuzz/fuzz_ctest.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability/reliability.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_ctest.cmake)
