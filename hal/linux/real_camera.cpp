#include "linux/real_camera.hpp"

#include <cstdio>

namespace autochroma::hal::linux_cameras {

void logLine(const CameraLog& log, const std::string& line) {
  if (log) {
    log(line);
  } else {
    std::fprintf(stderr, "camera: %s\n", line.c_str());
  }
}

}  // namespace autochroma::hal::linux_cameras
