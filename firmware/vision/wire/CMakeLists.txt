# vision's types on the wire (issue 22): colour models, the colour-map digest
# and segmented thumbnails as telemetry messages. Apart from autochroma_vision
# so that the per-frame code does not link protobuf; the firmware's telemetry
# and the ground station both link this.
add_library(autochroma_vision_wire STATIC model_messages.cpp thumbnail.cpp)
target_link_libraries(autochroma_vision_wire
  PUBLIC autochroma_vision autochroma_wire autochroma_proto autochroma_base
  PRIVATE autochroma_options)
