# cmake --install: the planner and sim libraries (static; sim twice, for libsumo and for
# libtraci), the public header <inlane/controller.hpp>, the CLI, and a package config, so
# that another project's
#   find_package(inlane REQUIRED)
#   target_link_libraries(app PRIVATE inlane::inlane SUMO::libsumocpp)          # libsumo loop
#   target_link_libraries(app PRIVATE inlane::inlane_traci SUMO::libtracicpp)   # libtraci loop
# builds against it (examples/CMakeLists.txt; ctest api_install_package does exactly that).
include(CMakePackageConfigHelpers)
set(INLANE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/inlane)

set_target_properties(inlane_planner PROPERTIES EXPORT_NAME planner)
set_target_properties(inlane_sim PROPERTIES EXPORT_NAME sim)
set_target_properties(inlane_sim_traci PROPERTIES EXPORT_NAME sim_traci)
install(TARGETS inlane_planner inlane_sim inlane_api inlane_sim_traci inlane_api_traci EXPORT inlaneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS inlane inlane-attach inlane-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_CURRENT_LIST_DIR}/inlane/controller.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/inlane)
install(EXPORT inlaneTargets NAMESPACE inlane:: DESTINATION ${INLANE_CMAKE_DIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/inlaneConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/inlaneConfig.cmake INSTALL_DESTINATION ${INLANE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/inlaneConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/inlaneConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/inlaneConfigVersion.cmake
        DESTINATION ${INLANE_CMAKE_DIR})
