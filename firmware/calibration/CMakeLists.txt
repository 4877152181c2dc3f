# Camera calibration from views of a chessboard (`autochroma calibrate`):
# finding the board (calib3d's findChessboardCorners, cornerSubPix),
# calibrateCamera, and writing the result into a robot description without
# disturbing the rest of its text. docs/cameras.md.
# Images are read through the OpenCV I/O plugin (hal/opencv_io), not imgcodecs.
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc calib3d)
add_library(autochroma_calibration STATIC board.cpp board_detection.cpp camera_calibration.cpp
            intrinsics_splice.cpp)
target_include_directories(autochroma_calibration PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_calibration
  PUBLIC autochroma_base
  PRIVATE autochroma_robot_file autochroma_opencv_io autochroma_image_io autochroma_options
          OpenCV::core OpenCV::imgproc OpenCV::calib3d)
