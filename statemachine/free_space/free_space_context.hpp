// What the free-space learning machine asks of the robot (seed 001): one
// abstract interface, so that tests mock it, force a state, send one event and
// assert the next state and the calls. The robot's implementation, over the
// HAL (omnidirectional camera, laser, wheels), lives beside it.
#pragma once

namespace autochroma::free_space {

class FreeSpaceContext {
 public:
  virtual ~FreeSpaceContext() = default;

  // Collecting: each control cycle drives on (the route stands in for the
  // paper's tele-operation); each laser scan goes into the occupancy grid and
  // each omni frame is kept when the robot has moved far enough since the last.
  // A new attempt: the route starts over and more frames will be kept.
  virtual void startAttempt() = 0;
  // Entering Collecting, also on resuming after a pause or a fault.
  virtual void resumeCollecting() = 0;
  virtual void drive() = 0;
  virtual void collectFrame() = 0;
  virtual bool enoughFrames() const = 0;  // training and test sets are full
  virtual bool routeFinished() const = 0;
  virtual void stopMotion() = 0;

  // Labelling: the laser's occupancy grid labels every kept bird-eye view
  // (free, obstacle, unknown), and the views split into training, held-out
  // and test sets.
  virtual void labelFrames() = 0;
  virtual bool enoughLabelledPixels() const = 0;

  // Training: the classifier on the training views' free pixels (eqs. 4-7),
  // its threshold chosen on the held-out views.
  virtual void train() = 0;
  // Validating: precision, recall and F (eqs. 9-11) on the test views.
  virtual void validate() = 0;
  virtual bool modelValid() const = 0;
  // Another attempt is allowed after a failed validation.
  virtual bool attemptsLeft() const = 0;

  // Publishing: the model streams out and is saved for camera-only robots.
  virtual void publish() = 0;
  // Done or Failed: the report.
  virtual void writeResults() = 0;
};

}  // namespace autochroma::free_space
