# OpenCV's imgcodecs and videoio behind a plugin loaded on first use
# (opencv_io.hpp says why: ~50 MB of shared libraries a run that reads no
# image and opens no camera never maps).
#   autochroma_opencv_io     the loader and the API everything else calls
#   autochroma-opencv-io     the plugin, libautochroma-opencv-io.so, the only
#                            code that calls imgcodecs or videoio
include(GNUInstallDirs)
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs videoio)

add_library(autochroma-opencv-io MODULE plugin.cpp v4l2_device.cpp)
set_target_properties(autochroma-opencv-io PROPERTIES PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
target_include_directories(autochroma-opencv-io PRIVATE ${PROJECT_SOURCE_DIR}/hal)
target_link_libraries(autochroma-opencv-io PRIVATE autochroma_hal autochroma_base_headers
                      OpenCV::core OpenCV::imgcodecs OpenCV::videoio autochroma_options)
# A private plugin, not a library others link: lib/autochroma/ (not the
# multiarch libdir), where the loader looks beside the binary's ../lib.
install(TARGETS autochroma-opencv-io LIBRARY DESTINATION lib/autochroma COMPONENT firmware)

add_library(autochroma_opencv_io STATIC loader.cpp)
target_include_directories(autochroma_opencv_io PUBLIC ${PROJECT_SOURCE_DIR}/hal)
target_compile_definitions(autochroma_opencv_io PRIVATE
  AUTOCHROMA_OPENCV_IO_BUILD_PATH="$<TARGET_FILE:autochroma-opencv-io>"
  AUTOCHROMA_OPENCV_IO_INSTALL_PATH="${CMAKE_INSTALL_PREFIX}/lib/autochroma/libautochroma-opencv-io.so")
target_link_libraries(autochroma_opencv_io PUBLIC autochroma_hal autochroma_base
                      PRIVATE ${CMAKE_DL_LIBS} autochroma_options)
# Whatever links the loader gets a plugin to load.
add_dependencies(autochroma_opencv_io autochroma-opencv-io)
