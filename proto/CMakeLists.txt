# The schemas, compiled once into one library that firmware and ground station
# share: everything on the wire and on disk is defined here.
find_package(Protobuf REQUIRED)
protobuf_generate_cpp(PROTO_SRCS PROTO_HDRS world.proto models.proto telemetry.proto robot.proto
                      record.proto)
add_library(autochroma_proto ${PROTO_SRCS} ${PROTO_HDRS})
# Generated code is not ours to warn about.
target_include_directories(autochroma_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(autochroma_proto PUBLIC protobuf::libprotobuf)
add_subdirectory(link)
add_subdirectory(wire)
