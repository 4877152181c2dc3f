# Issue 28, items 4 and 5: driving on the fused free-space map. The planner on
# synthetic rasters, the route and the bump reflex, the simulated bumper, the
# signed model protocol; and two real processes on 127.0.0.1: the laser robot
# learns and serves the model, the camera-only robot receives it and drives.
autochroma_test(freespace_drive_tests
  SOURCES planner_test.cpp route_and_bumps_test.cpp model_link_test.cpp drive_report_test.cpp
  LIBS autochroma_freespace_drive autochroma_freespace_drive_run autochroma_sim
       autochroma_world_file autochroma_sim_freespace_drive)

add_executable(freespace_drive_process_tests two_robots_test.cpp)
autochroma_use_test_pch(freespace_drive_process_tests)
target_include_directories(freespace_drive_process_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(freespace_drive_process_tests PRIVATE autochroma_link GTest::gtest
                      GTest::gtest_main autochroma_options)
target_compile_definitions(freespace_drive_process_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
  AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
add_dependencies(freespace_drive_process_tests autochroma)
gtest_discover_tests(freespace_drive_process_tests PROPERTIES LABELS integration TIMEOUT 120
                     DISCOVERY_TIMEOUT 120)
