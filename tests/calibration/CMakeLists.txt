# Camera calibration on chessboards rendered through a known lens
# (tests/support/checkerboard_renderer.hpp), and the robot-description splice.
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs)
autochroma_test(calibration_tests
  SOURCES camera_calibration_test.cpp intrinsics_splice_test.cpp
  LIBS autochroma_calibration autochroma_robot_file autochroma_hal OpenCV::core OpenCV::imgcodecs)
target_compile_definitions(calibration_tests PRIVATE
  AUTOCHROMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
