# Short end-to-end runs of Algorithm 1 in the simulator, on a small world, and
# perception on rendered frames of the lab.
autochroma_test(integration_tests SOURCES learning_run_test.cpp perception_render_test.cpp
                geometric_recovery_render_test.cpp
                LIBS autochroma_sim_run autochroma_geometric_recovery)
target_compile_definitions(integration_tests
  PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# Seed 001 end to end: free-space learning on the normal maze, and the saved
# model loaded by a camera-only robot.
autochroma_test(freespace_run_tests SOURCES freespace_run_test.cpp freespace_report_test.cpp
                LIBS autochroma_sim_freespace)
target_compile_definitions(freespace_run_tests
  PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")

# The real `autochroma run` as a process: stopped by SIGTERM and SIGINT, and
# run from a robot description.
autochroma_test(run_process_tests SOURCES run_signal_test.cpp service_run_test.cpp
                LIBS autochroma_vision autochroma_dynamixel_emulator autochroma_scip2_emulator
                     autochroma_hal_emulators)
target_compile_definitions(run_process_tests PRIVATE AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
                           AUTOCHROMA_NOSIM_BINARY="$<TARGET_FILE:autochroma-firmware-nosim>"
                           AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(run_process_tests autochroma autochroma-firmware-nosim)

# Integration only: the sanitizer build (AUTOCHROMA_BUILD_INTEGRATION_TESTS
# OFF) does not run them, so it does not build them.
if(AUTOCHROMA_BUILD_INTEGRATION_TESTS)
  # Issue 24 through the real binary: `autochroma run --state-dir` killed with
  # SIGKILL at 24 seeded random points of the lab (after output lines, inside a
  # state write, between the files of a save) and restarted each time, where no
  # validated colour may be lost or changed and each episode's last restart
  # reaches Done; and what a user sees of a bad state (docs/state.md).
  add_executable(state_kill_tests state_kill_test.cpp state_cli_test.cpp)
  autochroma_use_test_pch(state_kill_tests)
  target_include_directories(state_kill_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(state_kill_tests PRIVATE autochroma_state autochroma_learning GTest::gtest
                        GTest::gtest_main autochroma_options)
  target_compile_definitions(state_kill_tests PRIVATE
    AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
    AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds"
    AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(state_kill_tests autochroma)
  gtest_discover_tests(state_kill_tests PROPERTIES LABELS integration TIMEOUT 300
                       DISCOVERY_TIMEOUT 120)

  # Issue 25's hardware in the loop: the lab on the HIL robot, whose joints and
  # laser go through the real drivers over ptys to the emulators, with a bus
  # cut, an overloaded wheel and a silent laser injected at set robot times;
  # and the same lab through the binary, against the pure simulator.
  add_executable(hil_tests hil_fault_test.cpp hil_run_test.cpp)
  autochroma_use_test_pch(hil_tests)
  target_include_directories(hil_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(hil_tests PRIVATE autochroma_sim_run autochroma_hal_hil autochroma_robot_file
                        GTest::gtest GTest::gtest_main autochroma_options)
  target_compile_definitions(hil_tests PRIVATE
    AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
    AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds"
    AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(hil_tests autochroma)
  gtest_discover_tests(hil_tests PROPERTIES LABELS integration TIMEOUT 300 DISCOVERY_TIMEOUT 120)

  # Issue 27: a lamp goes off after learning; detection, relearning and
  # recovery judged as `experiment illumination` judges them.
  # Labelled integration, not unit: a whole learning run is minutes under ASan.
  add_executable(changing_light_tests changing_light_test.cpp)
  autochroma_use_test_pch(changing_light_tests)
  target_include_directories(changing_light_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(changing_light_tests PRIVATE autochroma_illumination_trial
                        autochroma_experiment_tables GTest::gtest GTest::gtest_main
                        autochroma_options)
  target_compile_definitions(changing_light_tests
    PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
  gtest_discover_tests(changing_light_tests PROPERTIES LABELS integration TIMEOUT 300
                       DISCOVERY_TIMEOUT 120)
endif()
