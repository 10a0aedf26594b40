# `inlane suite` end to end on a short uturn plus a broken scenario, then tools/report.py.
add_test(NAME suite_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/smoke/check_suite.py
                 $<TARGET_FILE:inlane> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/smoke/suite)
set_tests_properties(suite_smoke PROPERTIES LABELS smoke TIMEOUT 600)

# The same suite one run at a time and two at once: identical physics columns.
add_test(NAME suite_jobs_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/smoke/check_suite_jobs.py
                 $<TARGET_FILE:inlane> ${CMAKE_BINARY_DIR}/smoke/suite_jobs)
set_tests_properties(suite_jobs_smoke PROPERTIES LABELS smoke TIMEOUT 900)

# The penetration study (inlane suite --penetration) on a short scurve-traffic, with --resume.
add_test(NAME suite_penetration_smoke
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/smoke/check_suite_penetration.py
                 $<TARGET_FILE:inlane> ${CMAKE_BINARY_DIR}/smoke/suite_penetration)
set_tests_properties(suite_penetration_smoke PROPERTIES LABELS "smoke;fleet" TIMEOUT 600 PASS_REGULAR_EXPRESSION "penetration study ok")
