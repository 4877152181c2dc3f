# Tests of hal/linux: pty pairs end to end, UDP on 127.0.0.1 with ephemeral
# ports, file captures byte for byte, link URLs, the baud-rate throttle, and
# serial errors. None opens /dev/ttyS* or a fixed port, and none sleeps.
autochroma_test(hal_linux_tests
  SOURCES
    pty_link_test.cpp
    udp_link_test.cpp
    file_link_test.cpp
    link_url_test.cpp
    throttled_link_test.cpp
    serial_link_test.cpp
  LIBS autochroma_hal_linux)

# The cameras of hal/linux: YUYV golden bytes, the V4L2 camera through a fake
# capture device, the video camera on image sequences and a small video
# written here, and the factory. None opens /dev/video*, and none sleeps.
find_package(OpenCVModules REQUIRED COMPONENTS core imgcodecs videoio)
autochroma_test(hal_linux_camera_tests
  SOURCES
    yuyv_test.cpp
    v4l2_camera_test.cpp
    video_camera_test.cpp
    open_camera_test.cpp
    opencv_io_test.cpp
  LIBS autochroma_hal_linux_camera autochroma_opencv_io autochroma_image_io OpenCV::core
       OpenCV::imgcodecs OpenCV::videoio)
