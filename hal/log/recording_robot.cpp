#include "log/recording_robot.hpp"

namespace autochroma::hal_log {

int64_t RecordingClock::nowUs() const {
  const int64_t now = sink_.clock().nowUs();
  if (!sink_.observing()) sink_.write(Record{now, ClockRead{}});
  return now;
}

hal::CameraIntrinsics RecordingCamera::intrinsics() const {
  const hal::CameraIntrinsics v = inner_.intrinsics();
  sink_.write(CameraIntrinsicsRead{v});
  return v;
}

std::optional<hal::Frame> RecordingCamera::grab(hal::CameraStatus* status) {
  hal::CameraStatus s = hal::CameraStatus::kOk;
  CameraGrab g;
  g.frame = inner_.grab(&s);
  g.status = s;
  if (g.frame) ++frames_;
  // The frame moves into the record and back out: written, never copied.
  Record r{sink_.clock().nowUs(), std::move(g)};
  sink_.write(r);
  if (status != nullptr) *status = s;
  return std::move(std::get<CameraGrab>(r.body).frame);
}

hal::CameraPose RecordingCamera::pose() const {
  const hal::CameraPose v = inner_.pose();
  sink_.write(CameraPoseRead{v});
  return v;
}

hal::HeadLimits RecordingLocomotion::headLimits() const {
  const hal::HeadLimits v = inner_.headLimits();
  sink_.write(HeadLimitsRead{v});
  return v;
}

hal::HeadAngles RecordingLocomotion::head() const {
  const hal::HeadAngles v = inner_.head();
  sink_.write(HeadRead{v});
  return v;
}

void RecordingLocomotion::setHead(const hal::HeadAngles& angles) {
  sink_.write(SetHead{angles});
  inner_.setHead(angles);
}

void RecordingLocomotion::walk(const hal::WalkCommand& command) {
  sink_.write(Walk{command});
  inner_.walk(command);
}

hal::Odometry RecordingLocomotion::readOdometry() {
  const hal::Odometry v = inner_.readOdometry();
  sink_.write(OdometryRead{v});
  return v;
}

hal::JointStatus RecordingLocomotion::status() const {
  const hal::JointStatus v = inner_.status();
  sink_.write(JointStatusRead{v});
  return v;
}

void RecordingLocomotion::stop() {
  sink_.write(Stop{});
  inner_.stop();
}

bool RecordingRangeSensor::read(hal::RangeScan& scan) {
  const bool ready = inner_.read(scan);
  sink_.write(RangeRead{ready, scan});
  return ready;
}

hal::OmniIntrinsics RecordingOmniCamera::intrinsics() const {
  const hal::OmniIntrinsics v = inner_.intrinsics();
  sink_.write(OmniIntrinsicsRead{v});
  return v;
}

std::optional<hal::Frame> RecordingOmniCamera::grab() {
  Record r{sink_.clock().nowUs(), OmniGrab{inner_.grab()}};
  sink_.write(r);
  return std::move(std::get<OmniGrab>(r.body).frame);
}

RecordingRobotHal::RecordingRobotHal(hal::RobotHal& inner, LogWriter& writer)
    : inner_(inner),
      sink_(writer, inner.clock()),
      clock_(sink_),
      locomotion_(inner.locomotion(), sink_) {
  if (hal::Camera* c = inner.camera()) camera_.emplace(*c, sink_);
  if (hal::RangeSensor* r = inner.rangeSensor()) range_.emplace(*r, sink_);
  if (hal::OmniCamera* o = inner.omniCamera()) omni_.emplace(*o, sink_);
}

void RecordingRobotHal::endCycle(double period_s) {
  sink_.write(EndCycle{period_s});
  ++cycles_;
  // The cycle's records reach the file before the robot waits for the next.
  sink_.writer().endChunk();
  inner_.endCycle(period_s);
  if (stop_source_ != nullptr && !stop_ && stop_source_->load()) {
    sink_.write(StopRequest{});
    sink_.writer().endChunk();
    stop_ = true;
  }
}

const std::atomic<bool>* RecordingRobotHal::mirrorStop(const std::atomic<bool>* real) {
  stop_source_ = real;
  return &stop_;
}

}  // namespace autochroma::hal_log
