# Tests of firmware/telemetry and of `run --telemetry` (issue 5): envelope
# round trips, the parameter table and protocol, commands and signing, the
# scheduler under a baud-rate throttle, and sim runs streamed over a pty pair
# and into a raw capture. Time is a ManualClock; waiting is poll() on a
# descriptor with a timeout; nothing opens /dev/ttyS* or leaves 127.0.0.1.
autochroma_test(telemetry_tests
  SOURCES
    envelope_test.cpp
    param_table_test.cpp
    param_protocol_test.cpp
    command_handler_test.cpp
    scheduler_test.cpp
    end_to_end_test.cpp
  LIBS autochroma_run_telemetry autochroma_sim_run)
target_compile_definitions(telemetry_tests PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
