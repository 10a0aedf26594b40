# The planner library: plain structs in, plans out. No SUMO, no file I/O.
file(GLOB_RECURSE PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(inlane_planner STATIC ${PLANNER_SOURCES})
target_include_directories(inlane_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(inlane_planner PUBLIC Eigen3::Eigen PkgConfig::IPOPT NLopt::nlopt)
# The banded LDL^T's loops run over a few entries at a time (a KKT row's envelope is
# about 5 wide): GCC's vectorised versions, with their peeling and remainders, took a
# fifth more time than scalar loops (speed_bench CPU time, A/B in one session: 181-point
# cold 1.70 -> 1.33 ms, 81-point warm replan 0.285 -> 0.228 ms; vectorising the rest of
# the stagewise solver or not makes no difference).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/solvers/stagewise/banded_ldlt.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-tree-vectorize)
