# One executable per unit-test file so a broken test file does not hide the others.
include(GoogleTest)
file(GLOB UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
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

# Smoke simulations and CLI checks: each *.cmake file in smoke/ registers its own tests.
file(GLOB SMOKE_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smoke/*.cmake)
foreach(smoke_script ${SMOKE_SCRIPTS})
  include(${smoke_script})
endforeach()
