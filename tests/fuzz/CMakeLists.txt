# libFuzzer targets (configured with -DINLANE_FUZZ=ON and clang; see README.md here).
# Each links the planner (and, for the CSV readers, sim/io's reader sources: no SUMO).
set(FUZZ_TARGETS fuzz_csv_readers fuzz_phase_one fuzz_phase_two fuzz_path_time)
foreach(target ${FUZZ_TARGETS})
  add_executable(${target} ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
  target_link_libraries(${target} PRIVATE inlane_planner)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_sources(fuzz_csv_readers PRIVATE ${PROJECT_SOURCE_DIR}/sim/io/csv_table.cpp ${PROJECT_SOURCE_DIR}/sim/io/knots_csv.cpp
                                        ${PROJECT_SOURCE_DIR}/sim/io/obstacles_csv.cpp)
add_custom_target(fuzz_targets DEPENDS ${FUZZ_TARGETS})
