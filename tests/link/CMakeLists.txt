# Tests of proto/link (issue 5). The signing tests hash with OpenSSL directly,
# a second path to check the library's reused SHA-256 context against.
find_package(OpenSSL REQUIRED)
autochroma_test(link_tests
  SOURCES
    crc_x25_test.cpp
    messages_test.cpp
    frame_test.cpp
    parser_test.cpp
    signing_test.cpp
    tunnel_chunks_test.cpp
    status_text_chunks_test.cpp
    tlog_test.cpp
    router_test.cpp
  LIBS autochroma_link OpenSSL::Crypto)
