// A RobotHal that records: it wraps any RobotHal and its devices, passes
// every call through, and writes each input the firmware reads and each
// output it gives to a LogWriter, in call order, stamped with the robot's
// clock. Nothing in the firmware knows it is recorded; `run --record FILE`
// hands this to the loop instead of the backend's robot.
//
// A control cycle's records go to the file as one chunk when the cycle ends
// (endCycle), before the inner robot waits out the cycle.
//
// Like the devices it wraps, it is used from the control loop's thread only.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>

#include "hal/robot.hpp"
#include "log/log_writer.hpp"

namespace autochroma::hal_log {

// What every recording device shares: the writer and the inner clock that
// stamps records.
//
// While `observing` is set, clock reads are not recorded: code that only
// watches the run (telemetry asking the machine for its time in state) must
// not add inputs a replay without it would lack. A replay marks the same
// stretches (ReplaySource::setObserving) and serves them no records.
class RecordSink {
 public:
  RecordSink(LogWriter& writer, const hal::Clock& clock) : writer_(writer), clock_(clock) {}
  void setObserving(bool on) const { observing_ = on; }
  bool observing() const { return observing_; }
  // Stamped with the inner clock now (read without being recorded).
  void write(RecordBody body) const { writer_.append(Record{clock_.nowUs(), std::move(body)}); }
  void write(const Record& record) const { writer_.append(record); }
  LogWriter& writer() const { return writer_; }
  const hal::Clock& clock() const { return clock_; }

 private:
  LogWriter& writer_;
  const hal::Clock& clock_;
  mutable bool observing_ = false;
};

class RecordingClock final : public hal::Clock {
 public:
  explicit RecordingClock(const RecordSink& sink) : sink_(sink) {}
  int64_t nowUs() const override;

 private:
  const RecordSink& sink_;
};

class RecordingCamera final : public hal::Camera {
 public:
  RecordingCamera(hal::Camera& inner, const RecordSink& sink) : inner_(inner), sink_(sink) {}
  hal::CameraIntrinsics intrinsics() const override;
  std::optional<hal::Frame> grab(hal::CameraStatus* status) override;
  hal::CameraPose pose() const override;
  uint64_t frames() const { return frames_; }

 private:
  hal::Camera& inner_;
  const RecordSink& sink_;
  uint64_t frames_ = 0;
};

class RecordingLocomotion final : public hal::Locomotion {
 public:
  RecordingLocomotion(hal::Locomotion& inner, const RecordSink& sink)
      : inner_(inner), sink_(sink) {}
  hal::HeadLimits headLimits() const override;
  hal::HeadAngles head() const override;
  void setHead(const hal::HeadAngles& angles) override;
  void walk(const hal::WalkCommand& command) override;
  hal::Odometry readOdometry() override;
  hal::JointStatus status() const override;
  void stop() override;

 private:
  hal::Locomotion& inner_;
  const RecordSink& sink_;
};

class RecordingRangeSensor final : public hal::RangeSensor {
 public:
  RecordingRangeSensor(hal::RangeSensor& inner, const RecordSink& sink)
      : inner_(inner), sink_(sink) {}
  bool read(hal::RangeScan& scan) override;

 private:
  hal::RangeSensor& inner_;
  const RecordSink& sink_;
};

class RecordingOmniCamera final : public hal::OmniCamera {
 public:
  RecordingOmniCamera(hal::OmniCamera& inner, const RecordSink& sink)
      : inner_(inner), sink_(sink) {}
  hal::OmniIntrinsics intrinsics() const override;
  std::optional<hal::Frame> grab() override;

 private:
  hal::OmniCamera& inner_;
  const RecordSink& sink_;
};

class RecordingRobotHal final : public hal::RobotHal {
 public:
  RecordingRobotHal(hal::RobotHal& inner, LogWriter& writer);

  hal::Locomotion& locomotion() override { return locomotion_; }
  const hal::Clock& clock() const override { return clock_; }
  hal::Camera* camera() override { return camera_ ? &*camera_ : nullptr; }
  hal::RangeSensor* rangeSensor() override { return range_ ? &*range_ : nullptr; }
  hal::OmniCamera* omniCamera() override { return omni_ ? &*omni_ : nullptr; }
  void endCycle(double period_s) override;

  // A stop request (a signal handler's flag, `real`) is an input too: the
  // loop is to poll the flag returned instead, which takes `real`'s value
  // only as a cycle ends, where it is recorded, so that a replay stops at
  // the same cycle.
  const std::atomic<bool>* mirrorStop(const std::atomic<bool>* real);

  // The inner robot's clock, read without recording: for what watches the
  // run without being part of it (telemetry's rates, log stamps).
  const hal::Clock& unrecordedClock() const { return inner_.clock(); }
  const RecordSink& sink() const { return sink_; }
  uint64_t cycles() const { return cycles_; }
  uint64_t frames() const { return camera_ ? camera_->frames() : 0; }

 private:
  hal::RobotHal& inner_;
  RecordSink sink_;
  RecordingClock clock_;
  RecordingLocomotion locomotion_;
  std::optional<RecordingCamera> camera_;
  std::optional<RecordingRangeSensor> range_;
  std::optional<RecordingOmniCamera> omni_;
  uint64_t cycles_ = 0;
  const std::atomic<bool>* stop_source_ = nullptr;
  std::atomic<bool> stop_{false};
};

}  // namespace autochroma::hal_log
