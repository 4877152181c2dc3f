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
    integration_test.cpp
    ui_test.cpp
  LIBS autochroma_gs_core)
target_include_directories(groundstation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/telemetry)
target_compile_definitions(groundstation_tests PRIVATE
  AUTOCHROMA_BINARY="$<TARGET_FILE:autochroma>"
  AUTOCHROMA_GS_BINARY="$<TARGET_FILE:autochroma-gs>"
  AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
add_dependencies(groundstation_tests autochroma autochroma-gs)
