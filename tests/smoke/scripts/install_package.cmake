# cmake --install into a temporary prefix, then build examples/ out of tree against it as
# another project would (find_package(inlane) -> inlane::inlane, inlane::inlane_traci),
# run both examples and check they drive like the installed `inlane sim` (cmake -P):
#   -DBUILD_DIR=inlane's build -DSOURCE_DIR=checkout -DWORK=scratch dir -DCONFIG=x.sumocfg
#   -DEND=10 -DPYTHON=python3 -DCHECK=same_physics.py -DMIN_ROWS=n
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${what} failed (${code}):\n${out}${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(file include/inlane/controller.hpp lib/libinlane_sim.a lib/libinlane_sim_traci.a lib/libinlane_planner.a
             lib/cmake/inlane/inlaneConfig.cmake lib/cmake/inlane/inlaneTargets.cmake bin/inlane bin/inlane-attach)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "cmake --install did not install ${file}")
  endif()
endforeach()

# Nothing of the checkout or its build may leak in: the example sees only the prefix.
run("configuring examples/ against the prefix" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${WORK}/build
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${WORK}/build/CMakeCache.txt inlane_dir REGEX "^inlane_DIR:")
if(NOT inlane_dir STREQUAL "inlane_DIR:PATH=${prefix}/lib/cmake/inlane")
  message(FATAL_ERROR "find_package(inlane) did not find the installed package: ${inlane_dir}")
endif()
run("building the example" ${CMAKE_COMMAND} --build ${WORK}/build -j2)

# libtraci's Simulation::start connects to "localhost": a machine where that name does not
# resolve (a bare chroot without /etc/hosts) runs the libsumo example alone.
set(examples drive_scenario)
execute_process(COMMAND getent hosts localhost RESULT_VARIABLE no_localhost OUTPUT_QUIET ERROR_QUIET)
if(no_localhost EQUAL 0)
  list(APPEND examples drive_scenario_traci)
else()
  message(STATUS "localhost does not resolve here: drive_scenario_traci not run")
endif()
foreach(example ${examples})
  run("the installed ${example}" ${WORK}/build/${example} ${CONFIG} ${END} ${WORK}/${example})
  message(STATUS "${example}: ${last_output}")
endforeach()
run("the installed inlane sim" ${prefix}/bin/inlane sim --config ${CONFIG} --end ${END} --out ${WORK}/cli
    -- --seed 42 --no-warnings true)
foreach(example ${examples})
  run("same_physics.py" ${PYTHON} ${CHECK} ${WORK}/${example} ${WORK}/cli --min-rows ${MIN_ROWS})
  message(STATUS "${example}: ${last_output}")
endforeach()
