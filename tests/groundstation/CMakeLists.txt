# Tests of the ground station (issue 6): the decoding core and state
# aggregation on constructed frames, commands and parameters against the
# firmware's own handlers over a loopback, replay timing under a manual clock,
# and the real binaries together (UDP and pty on 127.0.0.1, record + replay,
# and the dashboard in tmux). Waiting is bounded polling, never sleeps.
autochroma_test(groundstation_tests
  SOURCES
    decoder_test.cpp
    command_sender_test.cpp
    param_client_test.cpp
    replay_source_test.cpp
    map_health_test.cpp
    integration_test.cpp
    ui_test.cpp
    map_health_ui_test.cpp
    pictures_test.cpp
    export_pictures_test.cpp
    freespace_ui_test.cpp
    fleet_test.cpp
    fleet_unit_test.cpp
    fleet_ui_test.cpp
    forward_test.cpp
  LIBS autochroma_gs_core autochroma_telemetry autochroma_robot_params)
target_include_directories(groundstation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/telemetry)
target_compile_definitions(groundstation_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
  AUTOCHROMA_GS_BINARY="$<TARGET_FILE:autochroma-gs>"
  AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
add_dependencies(groundstation_tests autochroma autochroma-gs)

# The ground station depends on the wire, the links and vision only
# (docs/architecture.md): gs_link_deps fails when autochroma-gs reaches any other
# of our targets through its link dependencies, naming the target and who
# links it. gs_link_deps_catches_forbidden proves the check can fail.
include(${CMAKE_CURRENT_SOURCE_DIR}/link_deps.cmake)
set(gs_link_deps_file ${CMAKE_CURRENT_BINARY_DIR}/gs_link_deps.txt)
cmake_language(EVAL CODE "
  cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]]
                 CALL autochroma_write_link_closure autochroma-gs [[${gs_link_deps_file}]])")
set(gs_allowed_deps
  autochroma_gs_core autochroma_proto autochroma_link autochroma_wire autochroma_hal
  autochroma_hal_linux autochroma_vision autochroma_vision_wire autochroma_image_io
  autochroma_opencv_io autochroma-opencv-io autochroma_base autochroma_options autochroma_warnings)
set(gs_required_deps autochroma_gs_core autochroma_proto autochroma_wire autochroma_hal_linux)
add_test(NAME gs_link_deps
  COMMAND ${CMAKE_COMMAND} -DDEPS_FILE=${gs_link_deps_file} -DROOT=autochroma-gs
          "-DALLOWED=${gs_allowed_deps}" "-DREQUIRED=${gs_required_deps}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_deps.cmake)
add_test(NAME gs_link_deps_catches_forbidden
  COMMAND ${CMAKE_COMMAND} -DDEPS_FILE=${CMAKE_CURRENT_SOURCE_DIR}/link_deps_forbidden.txt
          -DROOT=autochroma-gs "-DALLOWED=${gs_allowed_deps}"
          "-DREQUIRED=autochroma_proto" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_deps.cmake)
# Passes only on the error naming the forbidden target and who links it.
set_tests_properties(gs_link_deps_catches_forbidden PROPERTIES PASS_REGULAR_EXPRESSION
  "reaches:.*autochroma_telemetry \\(linked by autochroma_gs_core\\).*autochroma_hsm \\(linked by autochroma_telemetry\\)")
set_tests_properties(gs_link_deps gs_link_deps_catches_forbidden PROPERTIES LABELS unit)
