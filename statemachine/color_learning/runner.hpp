// One control cycle of colour learning: read the HAL, turn what it says into
// events for the Algorithm 1 machine, and run the machine to completion.
//
// A HAL fault or a lost camera sends the machine to Fault; when frames come
// again and the joints are well, Recovered resumes it through history.
#pragma once

#include "color_learning/color_learning_machine.hpp"
#include "color_learning/robot_context.hpp"
#include "hal/camera.hpp"
#include "hal/joints.hpp"

namespace autochroma::color_learning {

class Runner {
 public:
  Runner(Machine& machine, RobotContext& context, hal::Camera& camera, hal::Locomotion& legs)
      : machine_(machine), context_(context), camera_(camera), legs_(legs) {}

  // One cycle; returns false once the machine has finished (Done or Aborted).
  bool step();
  bool finished() const;

 private:
  Machine& machine_;
  RobotContext& context_;
  hal::Camera& camera_;
  hal::Locomotion& legs_;
};

}  // namespace autochroma::color_learning
