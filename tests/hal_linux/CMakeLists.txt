# Tests of hal/linux: pty pairs end to end, UDP on 127.0.0.1 with ephemeral
# ports, file captures byte for byte, link URLs, the baud-rate throttle, and
# serial errors. None opens /dev/ttyS* or a fixed port, and none sleeps.
autochroma_test(hal_linux_tests
  SOURCES
    pty_link_test.cpp
    udp_link_test.cpp
    file_link_test.cpp
    link_url_test.cpp
    throttled_link_test.cpp
    serial_link_test.cpp
  LIBS autochroma_hal_linux)
