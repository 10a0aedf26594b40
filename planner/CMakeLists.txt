# The planner library: plain structs in, plans out. No SUMO, no file I/O.
file(GLOB_RECURSE PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(inlane_planner STATIC ${PLANNER_SOURCES})
target_include_directories(inlane_planner PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(inlane_planner PUBLIC Eigen3::Eigen PkgConfig::IPOPT NLopt::nlopt)
