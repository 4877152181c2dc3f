# Telemetry on the robot (issue 5): the parameter table and protocol, operator
# commands, the rate-fitting scheduler and the streaming facade. It speaks
# MAVLink through autochroma_link and knows the state machine only through the
# generic hsm::Observer hook.
add_library(autochroma_telemetry STATIC
  rle_codec.cpp
  model_messages.cpp
  image_messages.cpp
  param_table.cpp
  param_file.cpp
  param_protocol.cpp
  command_handler.cpp
  scheduler.cpp
  streamer.cpp)
target_include_directories(autochroma_telemetry PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_telemetry
  PUBLIC autochroma_link autochroma_proto autochroma_hal autochroma_hsm autochroma_vision
         autochroma_base
  PRIVATE autochroma_options)

# The robot's tunables bound into a table: kept apart because it needs the
# colour-learning and planning structs, which the generic part does not.
add_library(autochroma_robot_params STATIC robot_params.cpp)
target_link_libraries(autochroma_robot_params
  PUBLIC autochroma_telemetry autochroma_color_learning_robot
  PRIVATE autochroma_options)
