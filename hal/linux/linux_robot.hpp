// A real robot's devices, built from its description (robot.proto): the
// hal::RobotHal the firmware's loop runs on outside the simulator.
//
// Its clock: CLOCK_MONOTONIC, and the loop is paced by the camera (a V4L2
// read, or a video played in real time, blocks until the next frame), so
// endCycle waits for nothing. A video played as fast as possible has its
// own time instead: a clock that endCycle moves one frame period on, so that
// timeouts measured in robot time mean what they mean on the robot.
//
// Devices whose drivers are not built yet are refused with the field named
// (the Dynamixel bus and the SCIP 2.0 laser: issue 25).
#pragma once

#include <memory>
#include <string>

#include "base/expected.hpp"
#include "hal/clock.hpp"
#include "hal/robot.hpp"
#include "linux/fixed_mount.hpp"
#include "linux/monotonic_clock.hpp"
#include "linux/open_camera.hpp"
#include "robot.pb.h"

namespace autochroma::hal::linux_robot {

class LinuxRobot final : public RobotHal {
 public:
  Locomotion& locomotion() override { return *locomotion_; }
  const Clock& clock() const override { return *clock_; }
  Camera* camera() override { return camera_.get(); }
  void endCycle(double period_s) override;

  const linux_cameras::RealCamera& realCamera() const { return *camera_; }
  // The fixed mount's counters, when the robot has one; nullptr otherwise.
  const FixedMount* fixedMount() const { return fixed_; }
  // Lines worth printing at start: what the camera accepted, what is left out.
  const std::string& startReport() const { return report_; }

  struct Options {
    // What the firmware is told of the camera (robot_file::cameraIntrinsics).
    CameraIntrinsics intrinsics;
    linux_cameras::CameraLog log;  // the camera's lines; empty: stderr
  };
  static base::Expected<std::unique_ptr<LinuxRobot>> build(const robot::Robot& description,
                                                           const Options& options);

 private:
  LinuxRobot() = default;

  std::unique_ptr<Clock> clock_;
  ManualClock* video_time_ = nullptr;  // set when the clock is the video's own
  std::unique_ptr<Locomotion> locomotion_;
  FixedMount* fixed_ = nullptr;
  std::unique_ptr<linux_cameras::RealCamera> camera_;
  std::string report_;
};

}  // namespace autochroma::hal::linux_robot
