# `inlane smooth`: the paper's U-turn through the CLI (Ipopt and SLSQP), and bad inputs
# that must fail with exit 2, a one-line reason and no output file (scripts/cli_check.cmake).
add_executable(uturn_knots_csv ${CMAKE_CURRENT_LIST_DIR}/uturn_knots_csv.cpp)
target_link_libraries(uturn_knots_csv PRIVATE inlane_planner)

set(SMOOTH_DIR ${CMAKE_CURRENT_BINARY_DIR}/smooth_cli)
file(MAKE_DIRECTORY ${SMOOTH_DIR})
set(SMOOTH_CHECK ${CMAKE_CURRENT_LIST_DIR}/scripts/cli_check.cmake)

add_test(NAME smooth_cli_knots COMMAND uturn_knots_csv ${SMOOTH_DIR}/uturn.csv uturn)
set_tests_properties(smooth_cli_knots PROPERTIES LABELS "unit;cli" FIXTURES_SETUP smooth_knots)

function(smooth_cli_test name expect)
  set(out ${SMOOTH_DIR}/${name}.csv)
  if(name STREQUAL "bad_out_folder")
    set(out ${SMOOTH_DIR}/no_such_folder/samples.csv)
  endif()
  add_test(NAME smooth_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DINLANE=$<TARGET_FILE:inlane> -DSUBCOMMAND=smooth "-DARGS=${ARGN};--out;${out}"
                   -DOUT=${out} -DEXPECT=${expect} -P ${SMOOTH_CHECK})
  set_tests_properties(smooth_cli_${name} PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED smooth_knots)
endfunction()

smooth_cli_test(uturn_ipopt "^solved" --knots ${SMOOTH_DIR}/uturn.csv --step 0.5)
smooth_cli_test(uturn_slsqp "^solved" --knots ${SMOOTH_DIR}/uturn.csv --solver slsqp --step 1.3)
smooth_cli_test(uturn_spacing "^solved" --knots ${SMOOTH_DIR}/uturn.csv --spacing 12 --max-deviation 0.2)

# Bad inputs, written here: each is the smallest file showing one problem.
file(WRITE ${SMOOTH_DIR}/no_xy.csv "a,b\n1,2\n3,4\n")
file(WRITE ${SMOOTH_DIR}/nan.csv "x,y\n0,0\nnan,1\n2,2\n")
file(WRITE ${SMOOTH_DIR}/one_point.csv "x,y\n1,2\n")
file(WRITE ${SMOOTH_DIR}/zero_length.csv "x,y\n1,2\n1,2\n1,2\n")
file(WRITE ${SMOOTH_DIR}/ragged.csv "x,y\n0,0\n1\n")
file(WRITE ${SMOOTH_DIR}/empty.csv "")
foreach(bad no_xy nan one_point zero_length ragged empty)
  smooth_cli_test(bad_${bad} bad --knots ${SMOOTH_DIR}/${bad}.csv)
endforeach()
smooth_cli_test(bad_missing_file bad --knots ${SMOOTH_DIR}/does_not_exist.csv)
smooth_cli_test(bad_solver bad --knots ${SMOOTH_DIR}/uturn.csv --solver fastest)
smooth_cli_test(bad_step bad --knots ${SMOOTH_DIR}/uturn.csv --step -1)
smooth_cli_test(bad_deviation bad --knots ${SMOOTH_DIR}/uturn.csv --max-deviation 0)
smooth_cli_test(bad_spacing bad --knots ${SMOOTH_DIR}/uturn.csv --spacing 0)
smooth_cli_test(bad_step_nan bad --knots ${SMOOTH_DIR}/uturn.csv --step nan)
smooth_cli_test(bad_step_tiny bad --knots ${SMOOTH_DIR}/uturn.csv --step 1e-9)
smooth_cli_test(bad_knots_folder bad --knots ${SMOOTH_DIR})
smooth_cli_test(bad_out_folder bad --knots ${SMOOTH_DIR}/uturn.csv)
add_test(NAME smooth_cli_help COMMAND inlane smooth --help)
set_tests_properties(smooth_cli_help PROPERTIES LABELS "unit;cli" PASS_REGULAR_EXPRESSION "--knots.*--out.*--max-deviation.*--spacing.*--step.*--solver")
set_tests_properties(smooth_cli_help PROPERTIES FAIL_REGULAR_EXPRESSION "\\.[0-9]*0000000|\\.[0-9]*9999999")
