# The schemas, compiled once into one library that firmware and ground station
# share: everything on the wire and on disk is defined here.
find_package(Protobuf REQUIRED)
protobuf_generate_cpp(WORLD_SRCS WORLD_HDRS world.proto)
add_library(autochroma_proto ${WORLD_SRCS} ${WORLD_HDRS})
# Generated code is not ours to warn about.
target_include_directories(autochroma_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(autochroma_proto PUBLIC protobuf::libprotobuf)
