#include "linux/linux_robot.hpp"

namespace autochroma::hal::linux_robot {

void LinuxRobot::endCycle(double period_s) {
  if (video_time_ != nullptr) video_time_->advanceSeconds(period_s);
}

base::Expected<std::unique_ptr<LinuxRobot>> LinuxRobot::build(const robot::Robot& description,
                                                              const Options& options) {
  std::unique_ptr<LinuxRobot> robot(new LinuxRobot());
  const robot::Camera& cam = description.camera();
  const bool own_time = cam.backend_case() == robot::Camera::kVideo &&
                        cam.video().pacing() == robot::AS_FAST_AS_POSSIBLE;
  if (own_time) {
    auto manual = std::make_unique<ManualClock>();
    robot->video_time_ = manual.get();
    robot->clock_ = std::move(manual);
  } else {
    robot->clock_ = std::make_unique<linux_hal::MonotonicClock>();
  }

  switch (description.joints().backend_case()) {
    case robot::Joints::kFixed: {
      auto fixed = std::make_unique<FixedMount>();
      robot->fixed_ = fixed.get();
      robot->locomotion_ = std::move(fixed);
      break;
    }
    case robot::Joints::kDynamixel:
      return base::Error{
          "joints.dynamixel: the Dynamixel Protocol 2.0 driver is not in this build yet "
          "(issue 25); for footage at a desk use joints { fixed {} }"};
    default:
      return base::Error{"joints: a real robot needs real joints (dynamixel or fixed)"};
  }
  if (description.has_range_sensor()) {
    // Colour learning does not use the laser; the free-space run will.
    robot->report_ +=
        "range_sensor.scip2: the SCIP 2.0 driver is not in this build yet (issue 25); the run "
        "goes on without the laser, which colour learning does not use\n";
  }

  linux_cameras::CameraOpenOptions open;
  Locomotion* legs = robot->locomotion_.get();
  open.head = [legs] { return legs->head(); };
  open.log = options.log;
  if (own_time) open.sleep = [](int64_t) {};  // never due later: nothing to wait for
  auto camera = linux_cameras::openCamera(cam, options.intrinsics, *robot->clock_, open);
  if (!camera) return base::Error{camera.error()};
  robot->camera_ = std::move(camera).value();
  return robot;
}

}  // namespace autochroma::hal::linux_robot
