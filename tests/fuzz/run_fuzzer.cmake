# cmake -DFUZZER=exe -DSECONDS=30 -DSEEDS=corpus_dir -DWORK=dir -P run_fuzzer.cmake
# One short libFuzzer run (seed 1: the same mutations every time, so that CI does not
# flake on a run's luck; longer runs by hand find more): new inputs in WORK/corpus (the repository's seeds are only
# read), a crash's input in WORK/crash-*, the statistics printed (executions, time).
file(MAKE_DIRECTORY ${WORK}/corpus)
execute_process(COMMAND ${CMAKE_COMMAND} -E env "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
                        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
                        ${FUZZER} -seed=1 -max_total_time=${SECONDS} -timeout=20 -rss_limit_mb=3000 -print_final_stats=1
                        -artifact_prefix=${WORK}/ ${WORK}/corpus ${SEEDS}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" runs "${err}")
string(REGEX MATCH "stat::average_exec_per_sec: *[0-9]+" speed "${err}")
message(STATUS "${FUZZER}: ${runs}, ${speed} (${SECONDS} s)")
if(NOT code EQUAL 0)
  string(LENGTH "${err}" length)
  math(EXPR from "${length} - 6000")
  if(from LESS 0)
    set(from 0)
  endif()
  string(SUBSTRING "${err}" ${from} -1 tail)
  message(FATAL_ERROR "${FUZZER} exited ${code}:\n${tail}")
endif()
