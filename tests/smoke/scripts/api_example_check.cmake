# The API example against `inlane sim` (cmake -P): the same scenario, seed and end time
# through the example's own libsumo loop and through the CLI drive the same (one code path).
#   -DEXAMPLE=drive_scenario -DINLANE=inlane -DCONFIG=x.sumocfg -DEND=20 -DOUT=dir -DPYTHON=python3
#   -DCHECK=same_physics.py -DMIN_ROWS=n
file(REMOVE_RECURSE ${OUT})
# libtraci's Simulation::start connects to "localhost" (a bare chroot has no /etc/hosts).
execute_process(COMMAND getent hosts localhost RESULT_VARIABLE no_localhost OUTPUT_QUIET ERROR_QUIET)
if(NOT no_localhost EQUAL 0 AND EXAMPLE MATCHES "traci")
  message("SKIP: localhost does not resolve on this machine (libtraci connects to it)")
  return()
endif()
execute_process(COMMAND ${EXAMPLE} ${CONFIG} ${END} ${OUT}/example RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "the example exited ${code}: ${out}${err}")
endif()
# (libtraci may print its connection retries before it.)
if(NOT out MATCHES "(^|\n)ego: [0-9.]+ m in [0-9.]+ s, max \\|a_c\\| [0-9.]+ m/s\\^2 \\(limit [0-9.]+\\), end time reached\n$")
  message(FATAL_ERROR "unexpected example output: '${out}'")
endif()
message(STATUS "example: ${out}")
execute_process(COMMAND ${INLANE} sim --config ${CONFIG} --end ${END} --out ${OUT}/cli -- --seed 42 --no-warnings true
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "inlane sim exited ${code}: ${err}")
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${OUT}/example ${OUT}/cli --min-rows ${MIN_ROWS}
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "example and inlane sim differ: ${out}${err}")
endif()
message(STATUS "${out}")
