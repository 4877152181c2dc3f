# Sensor logs (`run --record`, `replay`): the chunked file format, its writer
# and reader, and two RobotHal decorators: one that records every HAL input
# and output of any robot, and one that replays a recording and checks the
# outputs. Only the HAL's interfaces and base: nothing here knows the
# firmware, and the run's own header (proto/record.proto) is opaque bytes.
add_library(autochroma_hal_log STATIC
  log_records.cpp
  frame_codec.cpp
  record_description.cpp
  log_reader.cpp
  log_writer.cpp
  recording_robot.cpp
  replay_source.cpp
  replay_robot.cpp)
# Users write #include "log/log_writer.hpp".
target_include_directories(autochroma_hal_log PUBLIC ${PROJECT_SOURCE_DIR}/hal)
# zlib compresses frames when asked (frame_codec.hpp).
find_package(ZLIB REQUIRED)
target_link_libraries(autochroma_hal_log PUBLIC autochroma_hal autochroma_base
                      PRIVATE ZLIB::ZLIB autochroma_options)
