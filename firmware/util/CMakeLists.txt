add_library(autochroma_util crc32.cpp atomic_file.cpp)
target_include_directories(autochroma_util PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_util PRIVATE autochroma_options)
