# `inlane attach` (sim/attach/): the second TraCI client of a SUMO that
# tests/smoke/scripts/attach_check.py starts with --num-clients 2 and steps with Debian's
# traci; the attached run must drive exactly as an embedded `inlane sim` of the same
# scenario and seed (steps.csv and summary.json physics, same_physics.py): uturn to the
# ego's arrival, and town's first 30 s among its traffic (neighbours over TraCI).
foreach(entry uturn:0 town:30)
  string(REPLACE ":" ";" entry ${entry})
  list(GET entry 0 scenario)
  list(GET entry 1 end_s)
  set(until)
  if(NOT end_s EQUAL 0)
    set(until --end ${end_s})
  endif()
  add_test(NAME attach_${scenario}_same_as_embedded
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/scripts/attach_check.py $<TARGET_FILE:inlane>
                   ${PROJECT_SOURCE_DIR}/routes/${scenario}.sumocfg ${CMAKE_BINARY_DIR}/smoke/attach-${scenario} ${until})
  set_tests_properties(attach_${scenario}_same_as_embedded PROPERTIES LABELS "smoke;attach" TIMEOUT 300
                       ENVIRONMENT SUMO_HOME=/usr/share/sumo PASS_REGULAR_EXPRESSION "same physics" SKIP_REGULAR_EXPRESSION "SKIP: localhost")
endforeach()
