# SUMO networks are built from plain-XML sources with netconvert (see nets/README.md).
# The committed nets must be exactly what nets/build.sh produces from the sources.
add_test(NAME nets_match_sources COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build.sh --check)
set_tests_properties(nets_match_sources PROPERTIES LABELS unit TIMEOUT 120)

# Real-world nets and their random traffic are not committed: copied from SUMO's tools
# (nets/import_sumo_tools.sh -> nets/sumo-tools/) and generated on them
# (routes/generate_sumo_tools_traffic.sh -> routes/generated/) at build time, into ignored
# folders of the source tree, where routes/*.sumocfg name them by relative path.
# Rebuilt only when a source net or a script changes.
set(INLANE_SUMO_HOME "$ENV{SUMO_HOME}")
if(NOT INLANE_SUMO_HOME)
  set(INLANE_SUMO_HOME /usr/share/sumo)
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=${INLANE_SUMO_HOME}
                        ${CMAKE_CURRENT_SOURCE_DIR}/import_sumo_tools.sh --list
                OUTPUT_VARIABLE inlane_net_pairs OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
execute_process(COMMAND ${PROJECT_SOURCE_DIR}/routes/generate_sumo_tools_traffic.sh --list
                OUTPUT_VARIABLE inlane_traffic_files OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "\n" ";" inlane_net_pairs "${inlane_net_pairs}")
string(REPLACE "\n" ";" inlane_traffic_files "${inlane_traffic_files}")
set(inlane_net_sources)
set(inlane_net_copies)
foreach(pair ${inlane_net_pairs})
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 net_source)
  list(GET pair 1 net_copy)
  list(APPEND inlane_net_sources ${net_source})
  list(APPEND inlane_net_copies ${net_copy})
endforeach()
add_custom_command(OUTPUT ${inlane_net_copies}
                   COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=${INLANE_SUMO_HOME}
                           ${CMAKE_CURRENT_SOURCE_DIR}/import_sumo_tools.sh
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/import_sumo_tools.sh ${inlane_net_sources}
                   COMMENT "Copying the real-world nets from SUMO's tools into nets/sumo-tools/"
                   VERBATIM)
add_custom_command(OUTPUT ${inlane_traffic_files}
                   COMMAND ${CMAKE_COMMAND} -E env SUMO_HOME=${INLANE_SUMO_HOME}
                           ${PROJECT_SOURCE_DIR}/routes/generate_sumo_tools_traffic.sh
                   DEPENDS ${PROJECT_SOURCE_DIR}/routes/generate_sumo_tools_traffic.sh ${inlane_net_copies}
                   COMMENT "Generating random traffic on the real-world nets into routes/generated/"
                   VERBATIM)
add_custom_target(sumo_tools_scenarios ALL DEPENDS ${inlane_net_copies} ${inlane_traffic_files})

# The copies are exact and the generated traffic is the same every time.
add_test(NAME sumo_tools_nets_are_copies COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/import_sumo_tools.sh --check)
set_tests_properties(sumo_tools_nets_are_copies PROPERTIES LABELS unit TIMEOUT 60
                     ENVIRONMENT SUMO_HOME=${INLANE_SUMO_HOME})
add_test(NAME sumo_tools_traffic_deterministic
         COMMAND ${PROJECT_SOURCE_DIR}/routes/generate_sumo_tools_traffic.sh --check)
set_tests_properties(sumo_tools_traffic_deterministic PROPERTIES LABELS unit TIMEOUT 600
                     ENVIRONMENT SUMO_HOME=${INLANE_SUMO_HOME})
