# Telemetry on the robot (issue 5): the parameter table and protocol, operator
# commands, the rate-fitting scheduler and the streaming facade. It speaks
# MAVLink through autochroma_link and the wire vocabulary (autochroma_wire:
# parameter specs, command ids, codecs), and hears of state changes through
# its own TransitionSink: it links no state machine and no firmware module.
# The robot's parameters are bound in the app (firmware/app/robot_params.cpp).
add_library(autochroma_telemetry STATIC
  param_table.cpp
  param_file.cpp
  param_protocol.cpp
  command_handler.cpp
  scheduler.cpp
  streamer.cpp)
target_include_directories(autochroma_telemetry PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_telemetry
  PUBLIC autochroma_link autochroma_wire autochroma_proto autochroma_hal autochroma_base
  PRIVATE autochroma_options)
