// A camera that keeps count of the wall time spent inside grab(), so that the
// loop can tell its own work from waiting for (or, on the simulator,
// rendering) a frame, and of the frames its sequence numbers say were lost.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include "hal/camera.hpp"

namespace autochroma::app {

class TimedCamera final : public hal::Camera {
 public:
  explicit TimedCamera(hal::Camera& inner) : inner_(inner) {}

  hal::CameraIntrinsics intrinsics() const override { return inner_.intrinsics(); }
  hal::CameraPose pose() const override { return inner_.pose(); }
  std::optional<hal::Frame> grab(hal::CameraStatus* status) override {
    const auto start = std::chrono::steady_clock::now();
    std::optional<hal::Frame> frame = inner_.grab(status);
    grab_us_ +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    if (frame) {
      if (have_sequence_ && frame->sequence > last_sequence_ + 1)
        missing_ += frame->sequence - last_sequence_ - 1;
      last_sequence_ = frame->sequence;
      have_sequence_ = true;
    }
    return frame;
  }

  // Time inside grab() and frames missed since the last call.
  double takeGrabUs() { return std::exchange(grab_us_, 0.0); }
  int64_t takeMissing() { return std::exchange(missing_, 0); }

 private:
  hal::Camera& inner_;
  double grab_us_ = 0.0;
  int64_t missing_ = 0;
  uint32_t last_sequence_ = 0;
  bool have_sequence_ = false;
};

}  // namespace autochroma::app
