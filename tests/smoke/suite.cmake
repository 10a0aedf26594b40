# `inlane suite` end to end on a short uturn plus a broken scenario, then tools/report.py.
add_test(NAME suite_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/smoke/check_suite.py
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/suite)
set_tests_properties(suite_smoke PROPERTIES LABELS smoke TIMEOUT 600)
