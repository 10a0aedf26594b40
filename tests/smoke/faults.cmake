# Injected faults in closed loop (issue 15 §4): one short seeded run per fault with the
# test-only switch INLANE_FAULT (planner/solvers/fault_injection.hpp), checked by
# tests/smoke/scripts/check_fault_run.py: the vehicle commanded every step (the fallback
# rung in steps.csv), steps.csv and summary.json complete and consistent, NaN nowhere,
# no emergency braking, summary.json listing the fault ("injected_faults").
set(INLANE_FAULT_CHECK /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/check_fault_run.py)

# name | INLANE_FAULT | start | scenario | end | inlane sim options | checker options
# (options space-separated). Ipopt faults end after 1 s where SLSQP takes over: on the
# softened problem it takes up to 8 s a step (README Reliability).
set(INLANE_FAULT_CASES
    "ipopt_fail|ipopt_fail@t=5+1|5|uturn|10||--until 6 --no-rung-after ipopt --rung-after slsqp"
    "ipopt_nan|ipopt_nan@t=5+1|5|uturn|10||--until 6 --no-rung-after ipopt --rung-after slsqp"
    "ipopt_budget|ipopt_budget@t=5|5|uturn|15||--rung-after ipopt,previous_plan"
    "ipopt_budget_wall|ipopt_budget@t=5|5|scurve-traffic|20|--replan-budget 50|--rung-after ipopt,previous_plan"
    "solvers_fail|ipopt_fail@t=5,slsqp_fail@t=5|5|uturn|15||--no-rung-after ipopt,slsqp --rung-after braking"
    "guide_fail_kept|guide_fail@t=5+5|5|uturn|20||--guide-failures --rung-after ipopt"
    "guide_fail_none|guide_fail@t=0+3|0|uturn|20||--guide-failures --status no_guide_line --rung-after braking"
    "leader_removed|leader_removed@t=5|5|uturn-lead|20||"
    "ego_teleported|ego_teleported@t=5|5|uturn|20||"
    "sim_end|sim_end@t=5|5|uturn|20||--exit 1 --incomplete --ends-at 5"
    "neighbour_route_empty|neighbour_route_empty@t=5|5|scurve-traffic|30||")
foreach(case ${INLANE_FAULT_CASES})
  string(REPLACE "|" ";" fields "${case}")
  list(GET fields 0 name)
  list(GET fields 1 fault)
  list(GET fields 2 at)
  list(GET fields 3 scenario)
  list(GET fields 4 end)
  list(GET fields 5 sim_options)
  list(GET fields 6 extra)
  separate_arguments(sim_args UNIX_COMMAND "${sim_options}")
  separate_arguments(extra_args UNIX_COMMAND "${extra}")
  set(dir ${CMAKE_BINARY_DIR}/smoke/fault-${name})
  add_test(NAME fault_${name}
           COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo
                   ${INLANE_FAULT_CHECK} --fault ${fault} --at ${at} --end ${end} ${extra_args} ${dir} --
                   $<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/${scenario}.sumocfg --end ${end} ${sim_args}
                   --out ${dir} -- --seed 42 --no-warnings true)
  set_tests_properties(fault_${name} PROPERTIES LABELS "smoke;faults" TIMEOUT 300 PASS_REGULAR_EXPRESSION "fault run ok")
endforeach()

# A malformed switch is a usage error: exit 2, one line naming INLANE_FAULT, no files.
add_test(NAME fault_spec_malformed
         COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=/usr/share/sumo INLANE_FAULT=ipopt_fial@t=5
                 sh -c "rm -rf ${CMAKE_BINARY_DIR}/smoke/fault-bad; $<TARGET_FILE:inlane> sim --config ${PROJECT_SOURCE_DIR}/routes/uturn.sumocfg --end 5 --out ${CMAKE_BINARY_DIR}/smoke/fault-bad -- --seed 42; test $? -eq 2 && test ! -e ${CMAKE_BINARY_DIR}/smoke/fault-bad/summary.json && echo 'malformed fault spec refused'")
set_tests_properties(fault_spec_malformed PROPERTIES LABELS "smoke;faults" TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "INLANE_FAULT: unknown fault 'ipopt_fial'.*malformed fault spec refused")
