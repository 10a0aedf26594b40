# The SUMO side: libsumo adapter, closed loop, metrics, file I/O; and the thin CLI.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jobs/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sumo/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
add_library(inlane_sim STATIC ${SIM_SOURCES})
target_include_directories(inlane_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(inlane_sim PUBLIC inlane_planner SUMO::libsumocpp nlohmann_json::nlohmann_json)
target_compile_definitions(inlane_sim PUBLIC INLANE_VERSION="${PROJECT_VERSION}"
  INLANE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(inlane ${CLI_SOURCES})
target_link_libraries(inlane PRIVATE inlane_sim Boost::program_options)
