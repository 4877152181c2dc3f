# The ground station (issue 6): a decoding core without UI (autochroma_gs_core:
# frames -> messages and envelopes -> VehicleState; commands, parameters,
# tlog recording and replay, exports), and the autochroma-gs console on top.
# It depends on proto/ (the wire: messages, framing, and autochroma_wire's
# parameter specs, command ids and codecs), hal/linux (links) and
# firmware/vision (to rebuild colour maps from streamed models; vision_wire
# converts them), never on firmware internals: tests/groundstation's
# gs_link_deps fails when a link dependency reaches anything else.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NCURSESW REQUIRED IMPORTED_TARGET ncursesw)

add_library(autochroma_gs_core STATIC
  vehicle_state.cpp
  link_monitor.cpp
  decoder.cpp
  command_sender.cpp
  param_client.cpp
  source.cpp
  replay_source.cpp
  recorder.cpp
  json_output.cpp
  pictures.cpp
  options.cpp
  fleet.cpp
  links.cpp
  text_commands.cpp
  session.cpp
  half_block.cpp
  text_layout.cpp
  map_health_view.cpp)
target_include_directories(autochroma_gs_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autochroma_gs_core
  PUBLIC autochroma_link autochroma_proto autochroma_wire autochroma_hal_linux autochroma_vision
         autochroma_vision_wire autochroma_image_io autochroma_base
  PRIVATE autochroma_options)

add_executable(autochroma-gs main.cpp dashboard.cpp dashboard_panes.cpp canvas.cpp param_screen.cpp)
target_link_libraries(autochroma-gs PRIVATE autochroma_gs_core PkgConfig::NCURSESW autochroma_options)
