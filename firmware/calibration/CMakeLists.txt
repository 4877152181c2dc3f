# Camera calibration from views of a chessboard (`autochroma calibrate`):
# finding the board (calib3d's findChessboardCorners, cornerSubPix),
# calibrateCamera, and writing the result into a robot description without
# disturbing the rest of its text. docs/cameras.md.
find_package(OpenCVModules REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
add_library(autochroma_calibration STATIC board.cpp board_detection.cpp camera_calibration.cpp
            intrinsics_splice.cpp)
target_include_directories(autochroma_calibration PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(autochroma_calibration
  PUBLIC autochroma_base
  PRIVATE autochroma_robot_file autochroma_options OpenCV::core OpenCV::imgproc
          OpenCV::imgcodecs OpenCV::calib3d)
