# Sensor logs (issue 24): hal/log's format, writer, reader and replay robot
# (no simulator), then `run --record` and `replay` end to end.
autochroma_test(record_log_tests
  SOURCES log_format_test.cpp log_malformed_test.cpp
  LIBS autochroma_hal_log)
target_sources(record_log_tests PRIVATE replay_robot_test.cpp)

# The real executable: record short lab runs, replay them, tamper with them.
autochroma_test(record_cli_tests
  SOURCES record_cli_test.cpp
  LIBS autochroma_hal_log)
target_compile_definitions(record_cli_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
  AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(record_cli_tests autochroma)

# Operator commands over telemetry recorded in a sim run and replayed.
autochroma_test(record_commands_tests
  SOURCES record_commands_test.cpp
  LIBS autochroma_record autochroma_sim_run autochroma_link autochroma_world_file)
target_compile_definitions(record_log_tests PRIVATE
  AUTOCHROMA_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/fuzz_sensor_log")
