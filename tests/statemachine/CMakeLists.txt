# State-machine tests: the engine, and the machines built on it.
autochroma_test(hsm_tests
  SOURCES
    hsm_engine_test.cpp
    hsm_queue_test.cpp
    hsm_time_test.cpp
    hsm_validation_test.cpp
    hsm_diagram_test.cpp
  LIBS autochroma_hsm)

# Replaces global operator new to count allocations, so it is a binary of its own.
autochroma_test(hsm_allocation_tests
  SOURCES hsm_allocation_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/counting_new.cpp
  LIBS autochroma_hsm)

# Algorithm 1: the transition table on a mocked context, and the robot context
# and runner on mocked HAL devices. (The modules the context adapts are tested
# with theirs: tests/perception, tests/learning, tests/localization.)
autochroma_test(color_learning_tests
  SOURCES color_learning_test.cpp robot_context_test.cpp color_learning_diagram_test.cpp
  LIBS autochroma_color_learning_robot autochroma_world_file)
target_compile_definitions(color_learning_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Seed 001's free-space learning: the transition table on a mocked context.
autochroma_test(free_space_machine_tests
  SOURCES free_space_machine_test.cpp
  LIBS autochroma_free_space)
target_compile_definitions(free_space_machine_tests PRIVATE AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Its robot context on mocked HAL devices (omni camera, laser, wheels).
autochroma_test(free_space_robot_tests
  SOURCES free_space_robot_test.cpp
  LIBS autochroma_free_space_robot)

# The robot on the simulator for a short drive: scan-matched labels against
# dead reckoning's (issue 28, item 2).
autochroma_test(free_space_scan_match_tests
  SOURCES free_space_scan_match_test.cpp
  LIBS autochroma_free_space_robot autochroma_sim autochroma_world_file)
target_compile_definitions(free_space_scan_match_tests
  PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
