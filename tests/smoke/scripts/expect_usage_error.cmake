# Runs `inlane sim --screenshot` without --gui and prints "exit N: <stderr>" so that the
# test can match the code and the one-line message.
execute_process(COMMAND ${INLANE} sim --config ${CONFIG} --out ${OUT} --screenshot ${OUT}/view.png
                RESULT_VARIABLE code ERROR_VARIABLE message OUTPUT_QUIET)
string(STRIP "${message}" message)
message("exit ${code}: ${message}")
