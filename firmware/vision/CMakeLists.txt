add_library(autochroma_vision
  color_space.cpp
  gaussian_model.cpp
  histogram_model.cpp
  color_map.cpp
  color_map_scoring.cpp
  color_map_file.cpp
  segmentation.cpp
  regions.cpp)
target_include_directories(autochroma_vision PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_vision PUBLIC autochroma_hal autochroma_util
                      PRIVATE autochroma_options)
