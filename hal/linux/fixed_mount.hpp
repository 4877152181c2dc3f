// Locomotion for a camera on a fixed mount (robot.proto's `joints { fixed
// {} }`): nothing walks and nothing turns. Commands are counted, so a run on
// replayed footage can say how much motion the firmware asked for, and
// odometry is zero, which is true of a camera that stands still.
#pragma once

#include <cstdint>

#include "hal/joints.hpp"

namespace autochroma::hal::linux_robot {

class FixedMount final : public Locomotion {
 public:
  HeadLimits headLimits() const override { return {0.0, 0.0, 0.0, 0.0}; }
  HeadAngles head() const override { return {}; }
  void setHead(const HeadAngles& /*angles*/) override { ++head_commands_; }
  void walk(const WalkCommand& /*command*/) override { ++walk_commands_; }
  Odometry readOdometry() override { return {}; }
  JointStatus status() const override { return JointStatus::kOk; }
  void stop() override { ++stops_; }

  int64_t walkCommands() const { return walk_commands_; }
  int64_t headCommands() const { return head_commands_; }
  int64_t stops() const { return stops_; }

 private:
  int64_t walk_commands_ = 0;
  int64_t head_commands_ = 0;
  int64_t stops_ = 0;
};

}  // namespace autochroma::hal::linux_robot
