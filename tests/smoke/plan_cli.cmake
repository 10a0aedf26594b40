# `inlane plan`: the paper's Fig. 4 runs through the CLI, and bad inputs that must fail
# with exit 2, a one-line reason and no output file (checked by scripts/cli_check.cmake).
set(PLAN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plan_cli)
set(PLAN_INPUTS ${PLAN_DIR}/inputs)  # apart from the outputs, which each check removes first
file(MAKE_DIRECTORY ${PLAN_INPUTS})
# The knots come from the U-turn fixture, through the generator smooth_cli.cmake defines.
add_test(NAME plan_cli_knots COMMAND uturn_knots_csv ${PLAN_INPUTS}/uturn.csv uturn)
set_tests_properties(plan_cli_knots PROPERTIES LABELS "unit;cli" FIXTURES_SETUP plan_knots)

function(plan_cli_test name expect rows)
  cmake_parse_arguments(P "" "JSON_MATCH;OUT" "ARGS" ${ARGN})
  set(out ${PLAN_DIR}/${name}.csv)
  if(P_OUT)
    set(out ${P_OUT})
  endif()
  set(extra "")
  if(P_JSON_MATCH)
    set(extra "-DJSON_MATCH=${P_JSON_MATCH}")
  endif()
  add_test(NAME plan_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DINLANE=$<TARGET_FILE:inlane> -DSUBCOMMAND=plan "-DARGS=${P_ARGS};--out;${out}"
                   -DOUT=${out} -DEXPECT=${expect} -DROWS=${rows} ${extra}
                   -P ${CMAKE_CURRENT_LIST_DIR}/scripts/cli_check.cmake)
  set_tests_properties(plan_cli_${name} PROPERTIES LABELS "unit;cli" FIXTURES_REQUIRED plan_knots)
endfunction()

set(K --knots ${PLAN_INPUTS}/uturn.csv)
plan_cli_test(comfort "^optimal$" 181 ARGS ${K} --preset comfort JSON_MATCH "\"rung\":\"ipopt\"")
plan_cli_test(sport "^optimal$" 151 ARGS ${K} --preset sport --horizon 15)
plan_cli_test(stop "^optimal$" 181 ARGS ${K} --task stop --stop-s 130)
plan_cli_test(lead "^optimal$" 181 ARGS ${K} --lead 40,3,10 --buffer 5)
plan_cli_test(slsqp "^optimal$" 181 ARGS ${K} --solver slsqp JSON_MATCH "\"rung\":\"slsqp\"")
plan_cli_test(infeasible_start "^least_violation$" 81 ARGS ${K} --v0 25 --horizon 8)
plan_cli_test(weights "^optimal$" 81 ARGS ${K} --horizon 8 --weights jerk=5,ref_speed=0.5 --a-min -3 --ac-max 1.5)

# A lead vehicle as predicted obstacles: centre 42.5 m along the first straight (rear at
# 40 m), 3 m/s for 10 s: the path-time graph decides to follow it.
set(obstacles "id,t,x,y,heading,length,width\n")
foreach(step RANGE 0 10)
  math(EXPR x_tenths "425 + 30 * ${step}")
  math(EXPR x_int "${x_tenths} / 10")
  math(EXPR x_frac "${x_tenths} % 10")
  string(APPEND obstacles "lead,${step},${x_int}.${x_frac},0,0,5,1.8\n")
endforeach()
file(WRITE ${PLAN_INPUTS}/lead_obstacles.csv "${obstacles}")
plan_cli_test(obstacles "^optimal$" 181 ARGS ${K} --obstacles ${PLAN_INPUTS}/lead_obstacles.csv --ego-length 5 --ego-width 1.8
              JSON_MATCH "\"obstacles\":\\[{\"decision\":\"follow\"")

file(WRITE ${PLAN_INPUTS}/bad_obstacles.csv "id,t,x,y,heading,length,width\nlead,0,1,0,0,-5,1.8\n")
plan_cli_test(bad_no_knots bad 0 ARGS --v0 15)
plan_cli_test(bad_missing_knots_file bad 0 ARGS --knots ${PLAN_INPUTS}/does_not_exist.csv)
plan_cli_test(bad_preset bad 0 ARGS ${K} --preset fastest)
plan_cli_test(bad_task bad 0 ARGS ${K} --task park)
plan_cli_test(bad_lead bad 0 ARGS ${K} --lead 40,3)
plan_cli_test(bad_lead_number bad 0 ARGS ${K} --lead 40,x,3)
plan_cli_test(bad_dt bad 0 ARGS ${K} --dt 0)
plan_cli_test(bad_horizon bad 0 ARGS ${K} --horizon -1)
plan_cli_test(bad_v0 bad 0 ARGS ${K} --v0 -3)
plan_cli_test(bad_a_min bad 0 ARGS ${K} --a-min 1)
plan_cli_test(bad_solver bad 0 ARGS ${K} --solver fastest)
plan_cli_test(bad_weights bad 0 ARGS ${K} --weights speed=3)
plan_cli_test(bad_stop_behind bad 0 ARGS ${K} --task stop --stop-s -5)
plan_cli_test(bad_obstacles bad 0 ARGS ${K} --obstacles ${PLAN_INPUTS}/bad_obstacles.csv)
plan_cli_test(bad_unknown_option bad 0 ARGS ${K} --frobnicate 3)
file(WRITE ${PLAN_INPUTS}/empty.csv "")
file(WRITE ${PLAN_INPUTS}/header_only.csv "x,y\n")
file(WRITE ${PLAN_INPUTS}/empty_obstacles.csv "")
plan_cli_test(bad_empty_knots bad 0 ARGS --knots ${PLAN_INPUTS}/empty.csv)
plan_cli_test(bad_header_only_knots bad 0 ARGS --knots ${PLAN_INPUTS}/header_only.csv)
plan_cli_test(bad_empty_obstacles bad 0 ARGS ${K} --obstacles ${PLAN_INPUTS}/empty_obstacles.csv)
plan_cli_test(bad_missing_obstacles bad 0 ARGS ${K} --obstacles ${PLAN_INPUTS}/does_not_exist.csv)
plan_cli_test(bad_out_folder bad 0 ARGS ${K} --horizon 4 OUT ${PLAN_DIR}/no_such_folder/traj.csv)
plan_cli_test(bad_v0_nan bad 0 ARGS ${K} --v0 nan)
add_test(NAME plan_cli_help COMMAND inlane plan --help)
set_tests_properties(plan_cli_help PROPERTIES LABELS "unit;cli"
                     PASS_REGULAR_EXPRESSION "--knots.*--v0 arg \\(=15\\).*--vref.*--horizon.*--preset.*--task.*--lead.*--obstacles.*--solver.*--out.*")
set_tests_properties(plan_cli_help PROPERTIES FAIL_REGULAR_EXPRESSION "\\.[0-9]*0000000|\\.[0-9]*9999999")
