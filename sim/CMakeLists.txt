# The SUMO side: libsumo adapter, closed loop, metrics, file I/O; and the thin CLI.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/jobs/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sumo/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/sweep/*.cpp)
add_library(inlane_sim STATIC ${SIM_SOURCES})
target_include_directories(inlane_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(inlane_sim PUBLIC inlane_planner SUMO::libsumocpp nlohmann_json::nlohmann_json EXPAT::EXPAT)
# The checkout's paths mean nothing to an installed copy: build tree only.
target_compile_definitions(inlane_sim PUBLIC $<BUILD_INTERFACE:INLANE_VERSION="${PROJECT_VERSION}">
  $<BUILD_INTERFACE:INLANE_SOURCE_DIR="${PROJECT_SOURCE_DIR}">)

# The public API (sim/inlane/controller.hpp, included as <inlane/controller.hpp>): what
# find_package(inlane) gives as inlane::inlane (install.cmake).
add_library(inlane_api INTERFACE)
target_include_directories(inlane_api INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inlane_api INTERFACE inlane_sim)
set_target_properties(inlane_api PROPERTIES EXPORT_NAME inlane)
add_library(inlane::inlane ALIAS inlane_api)
# A program of the user's that links the installed package loads the reference BLAS too
# (CMakeLists.txt: INLANE_REFERENCE_BLAS_DIRS), so that it drives as `inlane sim` does.
string(REPLACE ";" ":" INLANE_REFERENCE_BLAS_RPATH "${INLANE_REFERENCE_BLAS_DIRS}")
set(INLANE_CONSUMER_LINK_OPTIONS "$<INSTALL_INTERFACE:LINKER:--disable-new-dtags>"
    "$<INSTALL_INTERFACE:LINKER:-rpath,${INLANE_REFERENCE_BLAS_RPATH}>")
target_link_options(inlane_api INTERFACE ${INLANE_CONSUMER_LINK_OPTIONS})

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(inlane ${CLI_SOURCES})
target_link_libraries(inlane PRIVATE inlane_sim Boost::program_options)

# The same SUMO side built against libtraci, for `inlane attach` (a TraCI client of a SUMO
# someone else runs): no source differs, sumo/traci_namespace.hpp maps libsumo:: onto
# libtraci's classes. A separate library and executable: both builds in one binary would
# define every symbol twice.
file(GLOB SIM_TRACI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/control/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/sumo/*.cpp)
add_library(inlane_sim_traci STATIC ${SIM_TRACI_SOURCES})
# In the build tree only: what compiles these sources (and sim/attach) the libtraci way.
target_include_directories(inlane_sim_traci PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_definitions(inlane_sim_traci PUBLIC $<BUILD_INTERFACE:LIBTRACI=1>
  $<BUILD_INTERFACE:INLANE_VERSION="${PROJECT_VERSION}">)
target_compile_options(inlane_sim_traci PUBLIC
  $<BUILD_INTERFACE:-include ${CMAKE_CURRENT_SOURCE_DIR}/sumo/traci_namespace.hpp>)
target_link_libraries(inlane_sim_traci PUBLIC inlane_planner SUMO::libtracicpp nlohmann_json::nlohmann_json EXPAT::EXPAT)

# The public API for a user's own libtraci loop: inlane::inlane_traci (the same header).
add_library(inlane_api_traci INTERFACE)
target_include_directories(inlane_api_traci INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(inlane_api_traci INTERFACE inlane_sim_traci)
set_target_properties(inlane_api_traci PROPERTIES EXPORT_NAME inlane_traci)
target_link_options(inlane_api_traci INTERFACE ${INLANE_CONSUMER_LINK_OPTIONS})
add_library(inlane::inlane_traci ALIAS inlane_api_traci)

add_executable(inlane-attach ${CMAKE_CURRENT_SOURCE_DIR}/attach/attach_main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/attach/attach_loop.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/controller_cli.cpp)
target_link_libraries(inlane-attach PRIVATE inlane_sim_traci Boost::program_options)
add_dependencies(inlane inlane-attach)  # `inlane attach` runs it

# `inlane sim --gui` runs inlane-gui: `inlane sim` built against libtraci, with sumo-gui.
add_executable(inlane-gui ${CMAKE_CURRENT_SOURCE_DIR}/gui/gui_main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/gui_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/sim_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/controller_cli.cpp)
target_link_libraries(inlane-gui PRIVATE inlane_sim_traci Boost::program_options)
add_dependencies(inlane inlane-gui)

include(install.cmake)
