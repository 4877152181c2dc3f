# The wire vocabulary both ends share (issue 22): the parameter specs as data,
# the command ids and results, the common-dialect constants, and the codecs of
# pictures and grids. It depends on the schemas and the base layer only, so
# the ground station links it without any of the firmware.
add_library(autochroma_wire STATIC
  param_spec.cpp
  robot_param_specs.cpp
  rle_codec.cpp
  image_messages.cpp)
# Users write #include "wire/param_spec.hpp".
target_include_directories(autochroma_wire PUBLIC ${PROJECT_SOURCE_DIR}/proto)
target_link_libraries(autochroma_wire PUBLIC autochroma_proto autochroma_base
                      PRIVATE autochroma_options)
