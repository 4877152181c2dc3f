# Tests of firmware/telemetry, proto/wire's codecs and specs, and of
# `run --telemetry` and `freespace --telemetry` (issues 5 and 22): envelope
# round trips, the parameter table, its bindings and protocol, commands and
# signing, the transition sink, the scheduler under a baud-rate throttle, and
# sim runs streamed over a pty pair and into a raw capture. Time is a
# ManualClock; waiting is poll() on a descriptor with a timeout; nothing opens
# /dev/ttyS* or leaves 127.0.0.1.
autochroma_test(telemetry_tests
  SOURCES
    envelope_test.cpp
    param_table_test.cpp
    param_protocol_test.cpp
    command_handler_test.cpp
    scheduler_test.cpp
    end_to_end_test.cpp
    param_binding_test.cpp
    transition_sink_test.cpp
    freespace_telemetry_test.cpp
    map_health_telemetry_test.cpp
  LIBS autochroma_run_telemetry autochroma_freespace_telemetry autochroma_sim_run
       autochroma_sim_freespace)
target_compile_definitions(telemetry_tests PRIVATE AUTOCHROMA_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
