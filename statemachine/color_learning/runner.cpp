#include "color_learning/runner.hpp"

namespace autochroma::color_learning {

bool Runner::finished() const {
  return machine_.isIn(kDone) || machine_.isIn(kAborted);
}

bool Runner::step() {
  if (finished()) return false;
  const bool joints_ok = legs_.status() != hal::JointStatus::kFault;
  hal::CameraStatus status = hal::CameraStatus::kOk;
  const std::optional<hal::Frame> frame = camera_.grab(&status);

  if (machine_.isIn(kFault)) {
    if (joints_ok && frame) machine_.post(hsm::Event::of(kRecovered));
  } else if (machine_.isIn(kLearning)) {
    if (!joints_ok) {
      machine_.post(hsm::Event::of(kHalFault));
    } else if (!frame && status == hal::CameraStatus::kLost) {
      machine_.post(hsm::Event::of(kCameraLost));
    }
  }
  machine_.run();
  if (frame && machine_.isIn(kLearning)) {
    context_.onFrame(*frame);
    machine_.post(hsm::Event::of(kTick));
    machine_.post(hsm::Event::of(kFrame));
    machine_.run();
  }
  return !finished();
}

}  // namespace autochroma::color_learning
