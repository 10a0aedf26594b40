# The fuzz targets' short runs in ctest (label fuzz), when clang++ and libFuzzer's runtime
# are on this machine (Debian: clang, libclang-rt-14-dev): fuzz_build configures and
# builds tests/fuzz in build/fuzz with clang, ASan and UBSan (-DINLANE_FUZZ=ON
# -DINLANE_SANITIZE=ON, only the fuzz targets: the planner and the CSV readers); each
# fuzz_<target> then runs INLANE_FUZZ_SECONDS (30) from the seed corpus in
# tests/fuzz/corpus/<target>/ (read only; new inputs go to build/fuzz/corpus/), and
# fuzz_<target>_regressions replays tests/fuzz/regressions/<target>/ strictly (INLANE_FUZZ_STRICT).
if(INLANE_FUZZ)
  return()  # this is the fuzz build itself
endif()
set(INLANE_FUZZ_SECONDS 30 CACHE STRING "seconds each fuzz target runs in ctest (label fuzz)")
find_program(INLANE_CLANGXX NAMES clang++ clang++-14)
if(NOT INLANE_CLANGXX)
  message(STATUS "fuzz tests: no clang++, not registered")
  return()
endif()
execute_process(COMMAND ${INLANE_CLANGXX} --print-runtime-dir OUTPUT_VARIABLE clang_runtime_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT EXISTS "${clang_runtime_dir}/libclang_rt.fuzzer-${CMAKE_SYSTEM_PROCESSOR}.a")
  message(STATUS "fuzz tests: no libFuzzer runtime in '${clang_runtime_dir}', not registered")
  return()
endif()
set(fuzz_binary_dir ${CMAKE_BINARY_DIR}/fuzz)
add_test(NAME fuzz_build
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBINARY=${fuzz_binary_dir} -DCLANGXX=${INLANE_CLANGXX}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_LIST_DIR}/build_fuzzers.cmake)
set_tests_properties(fuzz_build PROPERTIES LABELS fuzz FIXTURES_SETUP fuzzers TIMEOUT 2400)
foreach(target fuzz_csv_readers fuzz_phase_one fuzz_phase_two fuzz_path_time)
  add_test(NAME ${target}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_binary_dir}/tests/fuzz/${target} -DSECONDS=${INLANE_FUZZ_SECONDS}
                   -DSEEDS=${CMAKE_CURRENT_LIST_DIR}/corpus/${target} -DWORK=${fuzz_binary_dir}/runs/${target}
                   -P ${CMAKE_CURRENT_LIST_DIR}/run_fuzzer.cmake)
  math(EXPR fuzz_timeout "${INLANE_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzzers TIMEOUT ${fuzz_timeout})
  if(IS_DIRECTORY ${CMAKE_CURRENT_LIST_DIR}/regressions/${target})
    add_test(NAME ${target}_regressions
             COMMAND ${CMAKE_COMMAND} -DFUZZER=${fuzz_binary_dir}/tests/fuzz/${target}
                     -DINPUTS=${CMAKE_CURRENT_LIST_DIR}/regressions/${target} -P ${CMAKE_CURRENT_LIST_DIR}/run_regressions.cmake)
    set_tests_properties(${target}_regressions PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzzers TIMEOUT 300)
  endif()
endforeach()
