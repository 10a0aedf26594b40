# tools/paper_fig4.py: the paper's four Fig. 4 rows through `inlane plan`, tables and plot.
add_test(NAME paper_fig4_script
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/paper_fig4.py ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/smoke/paper)
set_tests_properties(paper_fig4_script PROPERTIES LABELS smoke TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "paper_fig4: .*fig4.md")
