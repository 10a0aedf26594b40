# SUMO networks are built from plain-XML sources with netconvert (see nets/README.md).
# The committed nets must be exactly what nets/build.sh produces from the sources.
add_test(NAME nets_match_sources COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build.sh --check)
set_tests_properties(nets_match_sources PROPERTIES LABELS unit TIMEOUT 120)
