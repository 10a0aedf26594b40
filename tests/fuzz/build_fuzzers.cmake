# cmake -DSOURCE=repo -DBINARY=dir -DCLANGXX=clang++ [-DLAUNCHER=ccache] -P build_fuzzers.cmake
# Configures the fuzz build (clang, libFuzzer coverage, ASan + UBSan) and builds only the
# fuzz targets.
set(configure ${CMAKE_COMMAND} -S ${SOURCE} -B ${BINARY} -DCMAKE_CXX_COMPILER=${CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DINLANE_FUZZ=ON -DINLANE_SANITIZE=ON)
if(LAUNCHER)
  list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
execute_process(COMMAND ${configure} RESULT_VARIABLE code OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz build failed (${code})")
endif()
cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY} --target fuzz_targets --parallel ${cores} RESULT_VARIABLE code)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed (${code})")
endif()
