# The API example, built two ways: inside inlane's build (add_subdirectory: the targets
# exist) and on its own against an installed inlane (find_package), as a user would:
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/your/prefix && cmake --build build-example
# Twice each: drive_scenario in a libsumo loop, drive_scenario_traci in a libtraci one.
cmake_minimum_required(VERSION 3.25)
project(inlane_examples LANGUAGES CXX)

if(NOT TARGET inlane::inlane)
  find_package(inlane REQUIRED)
endif()

add_executable(drive_scenario drive_scenario.cpp)
target_compile_features(drive_scenario PRIVATE cxx_std_17)
target_link_libraries(drive_scenario PRIVATE inlane::inlane SUMO::libsumocpp)

add_executable(drive_scenario_traci drive_scenario.cpp)
target_compile_features(drive_scenario_traci PRIVATE cxx_std_17)
target_compile_definitions(drive_scenario_traci PRIVATE INLANE_EXAMPLE_TRACI)
target_link_libraries(drive_scenario_traci PRIVATE inlane::inlane_traci SUMO::libtracicpp)
