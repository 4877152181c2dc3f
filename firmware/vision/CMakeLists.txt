add_library(autochroma_vision
  color_space.cpp
  gaussian_model.cpp
  histogram_model.cpp
  color_map.cpp
  color_map_scoring.cpp
  color_map_file.cpp
  segmentation.cpp
  regions.cpp
  lens_rectifier.cpp
  visualize.cpp
  picture_text.cpp
  picture_labels.cpp
  color_map_picture.cpp
  label_classes.cpp
  label_scoring.cpp)
target_include_directories(autochroma_vision PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_vision PUBLIC autochroma_hal autochroma_base
                      PRIVATE autochroma_options)

# Image files in and out, through OpenCV's codecs; kept out of the core so the
# per-frame path and the ground station do not need OpenCV.
# PNGs are written by our own encoder on zlib (png_encoder.hpp says why) and
# images are read through the OpenCV I/O plugin (hal/opencv_io/opencv_io.hpp).
find_package(ZLIB REQUIRED)
add_library(autochroma_image_io image_io.cpp labelled_frames.cpp png_encoder.cpp)
target_link_libraries(autochroma_image_io PUBLIC autochroma_vision
                      PRIVATE autochroma_opencv_io ZLIB::ZLIB autochroma_options)
