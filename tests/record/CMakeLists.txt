# Sensor logs (issue 24): hal/log's format, writer, reader and replay robot
# (no simulator), then `run --record` and `replay` end to end.
autochroma_test(record_log_tests
  SOURCES log_format_test.cpp
  LIBS autochroma_hal_log)
target_sources(record_log_tests PRIVATE replay_robot_test.cpp)
