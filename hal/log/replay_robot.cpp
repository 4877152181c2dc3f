#include "log/replay_robot.hpp"

namespace autochroma::hal_log {

hal::CameraIntrinsics ReplayCamera::intrinsics() const {
  if (const auto* r = source_.take<CameraIntrinsicsRead>("read the camera's intrinsics"))
    intrinsics_ = r->value;
  return intrinsics_;
}

std::optional<hal::Frame> ReplayCamera::grab(hal::CameraStatus* status) {
  auto* r = source_.take<CameraGrab>("grabbed a camera frame");
  if (status != nullptr) *status = r != nullptr ? r->status : hal::CameraStatus::kNoFrame;
  if (r == nullptr) return std::nullopt;
  return std::move(r->frame);
}

hal::CameraPose ReplayCamera::pose() const {
  if (const auto* r = source_.take<CameraPoseRead>("read the camera's pose")) pose_ = r->value;
  return pose_;
}

hal::HeadLimits ReplayLocomotion::headLimits() const {
  if (const auto* r = source_.take<HeadLimitsRead>("read the head's limits")) limits_ = r->value;
  return limits_;
}

hal::HeadAngles ReplayLocomotion::head() const {
  if (const auto* r = source_.take<HeadRead>("read the head's angles")) head_ = r->value;
  return head_;
}

void ReplayLocomotion::setHead(const hal::HeadAngles& angles) {
  source_.expect(SetHead{angles});
}

void ReplayLocomotion::walk(const hal::WalkCommand& command) {
  source_.expect(Walk{command});
}

hal::Odometry ReplayLocomotion::readOdometry() {
  const auto* r = source_.take<OdometryRead>("read odometry");
  return r != nullptr ? r->value : hal::Odometry{};
}

hal::JointStatus ReplayLocomotion::status() const {
  const auto* r = source_.take<JointStatusRead>("read the joints' status");
  return r != nullptr ? r->value : hal::JointStatus::kOk;
}

void ReplayLocomotion::stop() {
  source_.expect(Stop{});
}

bool ReplayRangeSensor::read(hal::RangeScan& scan) {
  auto* r = source_.take<RangeRead>("read the range sensor");
  if (r == nullptr) return false;
  scan = std::move(r->scan);
  return r->ready;
}

hal::OmniIntrinsics ReplayOmniCamera::intrinsics() const {
  if (const auto* r = source_.take<OmniIntrinsicsRead>("read the omni camera's intrinsics"))
    intrinsics_ = r->value;
  return intrinsics_;
}

std::optional<hal::Frame> ReplayOmniCamera::grab() {
  auto* r = source_.take<OmniGrab>("grabbed an omni frame");
  if (r == nullptr) return std::nullopt;
  return std::move(r->frame);
}

ReplayRobotHal::ReplayRobotHal(ReplaySource& source, const ReplayDevices& devices)
    : source_(source), clock_(source), passive_clock_(source), locomotion_(source) {
  if (devices.camera) camera_.emplace(source);
  if (devices.range_sensor) range_.emplace(source);
  if (devices.omni_camera) omni_.emplace(source);
}

void ReplayRobotHal::endCycle(double period_s) {
  source_.expect(EndCycle{period_s});
  source_.cycleEnded();
}

}  // namespace autochroma::hal_log
