// A described robot for tests of the firmware without the simulator: its
// camera is footage (three real camera frames of testdata/realdata in a
// directory, looped) on a fixed mount, and its state is kept beside it, not
// in /var/lib. The test binary defines AUTOCHROMA_SOURCE_DIR.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace autochroma::testing {

// TempDir()/name/robot.textproto, its frames/ and state/; `pacing` is the
// video camera's (REALTIME or AS_FAST_AS_POSSIBLE); `extra` is appended to
// the description (a telemetry section, say).
inline std::filesystem::path footageRobot(const std::string& name, const std::string& pacing,
                                          const std::string& extra = "") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "frames");
  int copied = 0;
  for (const auto& e : fs::directory_iterator(AUTOCHROMA_SOURCE_DIR "/testdata/realdata/dev")) {
    const std::string f = e.path().filename().string();
    if (f.find("_cam0_") == std::string::npos || f.find("_mask") != std::string::npos) continue;
    fs::copy_file(e.path(), dir / "frames" / f);
    if (++copied == 3) break;
  }
  EXPECT_EQ(copied, 3);
  std::ofstream(dir / "robot.textproto")
      << "name: \"desk\"\ncamera {\n  video { path: \"" << (dir / "frames").string()
      << "\" pacing: " << pacing << " loop: true }\n"
      << "  width_px: 304 height_px: 400 frame_rate_hz: 30\n"
      << "  fov_horizontal_deg: 60 fov_vertical_deg: 75\n  mount { height_m: 0.3 }\n}\n"
      << "joints { fixed {} }\n"
      << "state_dir: \"" << (dir / "state").string() << "\"\n"
      << extra;
  return dir;
}

}  // namespace autochroma::testing
