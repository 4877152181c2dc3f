// A robot whose control cycles are paced by the wall clock: the simulator
// run as a real robot runs (`run --realtime`, or `loop { realtime: true }` in
// a robot description), so that the telemetry, the ground station and the
// loop's budget see real time. Everything but endCycle is the inner robot's.
#pragma once

#include "hal/cycle_pacer.hpp"
#include "hal/robot.hpp"

namespace autochroma::app {

class PacedRobot final : public hal::RobotHal {
 public:
  PacedRobot(hal::RobotHal& inner, const hal::Clock& wall, hal::CyclePacer::SleepUntil sleep)
      : inner_(inner), pacer_(wall, std::move(sleep)) {}

  hal::Locomotion& locomotion() override { return inner_.locomotion(); }
  const hal::Clock& clock() const override { return inner_.clock(); }
  hal::Camera* camera() override { return inner_.camera(); }
  hal::RangeSensor* rangeSensor() override { return inner_.rangeSensor(); }
  hal::OmniCamera* omniCamera() override { return inner_.omniCamera(); }
  void endCycle(double period_s) override {
    inner_.endCycle(period_s);
    pacer_.endCycle(period_s);
  }
  int64_t lateCycles() const { return pacer_.lateCycles(); }

 private:
  hal::RobotHal& inner_;
  hal::CyclePacer pacer_;
};

}  // namespace autochroma::app
