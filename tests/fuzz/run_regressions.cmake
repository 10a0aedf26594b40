# cmake -DFUZZER=exe -DINPUTS=dir -P run_regressions.cmake
# Replays each input in INPUTS once (files, not a corpus folder: libFuzzer would write into
# it) with INLANE_FUZZ_STRICT=1, so that a limit broken without a flag is fatal: these are
# inputs a long run found, kept so that what was fixed stays fixed.
file(GLOB inputs ${INPUTS}/*)
if(NOT inputs)
  message(FATAL_ERROR "no regression inputs in ${INPUTS}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env INLANE_FUZZ_STRICT=1 "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
                        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1" ${FUZZER} -runs=1 ${inputs}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
list(LENGTH inputs count)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "${FUZZER} exited ${code} on one of ${count} inputs in ${INPUTS}:\n${err}")
endif()
message(STATUS "${FUZZER}: ${count} regression inputs replayed")
