# Robot descriptions in protobuf text format (proto/robot.proto,
# robots/*.textproto): parsing, the checks, and what the firmware is told of
# its devices (robot_file.hpp). It shares the world files' text parser.
add_library(autochroma_robot_file robot_file.cpp robot_checks.cpp)
target_include_directories(autochroma_robot_file PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_robot_file PUBLIC autochroma_world_file autochroma_hal
                      autochroma_proto autochroma_base PRIVATE autochroma_options)
