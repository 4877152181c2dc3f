# MAVLink v2 framing, CRC, signing and TUNNEL chunking (issue 5).
find_package(OpenSSL REQUIRED)

add_library(autochroma_link STATIC
  crc_x25.cpp
  status_text_chunks.cpp
  messages.cpp
  frame.cpp
  sender.cpp
  parser.cpp
  sha256.cpp
  signing.cpp
  tunnel_chunks.cpp
  tlog.cpp
  router.cpp)
# Users write #include "link/frame.hpp".
target_include_directories(autochroma_link PUBLIC ${PROJECT_SOURCE_DIR}/proto)
# base/expected.hpp appears in our public headers.
target_link_libraries(autochroma_link PUBLIC autochroma_base PRIVATE OpenSSL::Crypto
                      autochroma_options)
