// gmock double of the omnidirectional camera (seed 001's catadioptric camera).
#pragma once

#include <gmock/gmock.h>

#include <optional>

#include "hal/omni_camera.hpp"

namespace autochroma::testing {

class MockOmniCamera : public hal::OmniCamera {
 public:
  MOCK_METHOD(hal::OmniIntrinsics, intrinsics, (), (const, override));
  MOCK_METHOD(std::optional<hal::Frame>, grab, (), (override));
};

}  // namespace autochroma::testing
