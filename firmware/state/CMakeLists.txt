# The state directory (issue 24, docs/state.md): what the robot learnt kept
# across crashes, kills and power cuts. Every file atomic and checksummed; the
# journal of validated colours is the commit point; damage is reported by byte
# and set aside. Firmware layer: vision's models and map, learning's records.
add_library(autochroma_state STATIC byte_codec.cpp sealed_file.cpp journal.cpp model_file.cpp
  params_file.cpp state_layout.cpp state_write.cpp state_loader.cpp state_directory.cpp)
target_include_directories(autochroma_state PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_state
  PUBLIC autochroma_learning autochroma_vision autochroma_vision_wire autochroma_base
  PRIVATE autochroma_options)
