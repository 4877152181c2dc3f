# Linux byte links behind hal::ByteLink: serial (libserialport), pty (termios),
# UDP, file capture and playback, the URL factory, and the baud-rate throttle.
#
# Headers are included as "linux/xxx.hpp" with ${PROJECT_SOURCE_DIR}/hal on the
# include path. `linux` is a predefined macro only with GNU extensions
# (-std=gnu++20), and even then a quoted header name is never macro-expanded,
# so the spelling is safe. Because hal/ is an -I directory, a file here named
# like a kernel header (<linux/serial.h>...) would shadow it; keep to .hpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)

add_library(autochroma_hal_linux STATIC
  posix_fd.cpp
  termios_config.cpp
  serial_link.cpp
  pty_link.cpp
  udp_link.cpp
  file_link.cpp
  throttled_link.cpp
  link_url.cpp
  open_byte_link.cpp
  monotonic_clock.cpp)
target_include_directories(autochroma_hal_linux PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(autochroma_hal_linux
  PUBLIC autochroma_hal autochroma_base
  PRIVATE autochroma_options PkgConfig::SERIALPORT)
