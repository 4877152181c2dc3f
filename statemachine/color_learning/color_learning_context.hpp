// What the Algorithm 1 machine asks of the robot: one abstract interface, so
// that tests mock it, force a state, send one event and assert the next state
// and the calls. The robot's implementation (over the HAL, the
// planner, the learner and the colour map) lives beside the application.
#pragma once

namespace autochroma::color_learning {

class ColorLearningContext {
 public:
  virtual ~ColorLearningContext() = default;

  // Algorithm 1 line 4, BestColorToLearn (eq. 6): picks the next colour to
  // learn among those left. colorChosen() is false when none is left, and
  // line 3's loop ends.
  virtual void chooseNextColor() = 0;
  virtual bool colorChosen() const = 0;
  // Line 2 and 26: Time_st = CurrTime, and the rotation count starts at 0.
  virtual void beginColor() = 0;
  // Line 24, first half: CurrTime - Time_st >= Time[Color].
  virtual bool colorTimeExceeded() const = 0;

  // Lines 5-7: the best candidate region (eq. 7), BestTargetPose, and
  // RequiredMotion, which starts walking there.
  virtual void planTarget() = 0;
  // Line 8, TargetRegionFound: an image region satisfying the shape, size and
  // geometric constraints of the candidate, in the latest frame.
  virtual bool targetRegionFound() const = 0;
  // RequiredMotion in closed loop: re-aims at the target pose from the latest
  // pose estimate, each frame while moving.
  virtual void steer() = 0;
  // The pose estimate has reached the target pose.
  virtual bool atTargetPose() const = 0;
  // Line 22: rotate in place, summing the rotation.
  virtual void startRotation() = 0;
  // Line 24, second half: RotationAngle >= Ang_th.
  virtual bool rotationExceeded() const = 0;
  virtual void stopMotion() = 0;

  // Seed 000's recovery "using additional geometric constraints": near the
  // target, with the pose too uncertain for the candidate search and no known
  // landmark to turn to, the robot stops and fits the world model's geometry
  // to a few views (perception/geometric_recovery.hpp) before it samples.
  virtual bool poseUncertain() const = 0;
  virtual void beginRelocalising() = 0;  // on entry: stands still, forgets old views
  virtual void relocalise() = 0;         // each frame: a view, a fit, or a turn
  virtual bool poseFixed() const = 0;    // the fit was accepted: walk on
  // No view fitted one pose clearly: the walk goes on with the pose it had,
  // and recovers no more for this target.
  virtual bool relocalisationFailed() const = 0;

  // Line 9: adds the candidate region's pixels of the latest frame to
  // Observed, leaving out pixels near the known colours' means.
  virtual void collectSamples() = 0;
  // Enough frames at this pose to suppress image noise.
  virtual bool enoughSamples() const = 0;
  // The candidate has not been seen for several frames while collecting
  // (the robot slipped, or a pose correction moved the prediction off it):
  // plan the target again rather than wait for Time[Color] to run out.
  virtual bool candidateLost() const = 0;
  // A wall much longer than the view is sampled at several stations along it
  // (planning/stations.hpp), into one Observed: stationSampled() says this
  // station has given its frames and another remains; nextStation() walks
  // on, keeping Observed.
  virtual bool stationSampled() const = 0;
  virtual void nextStation() = 0;
  // The search at a later station came round empty, but the stations before
  // gave Algorithm 2 enough to test.
  virtual bool stationMissed() const = 0;
  // Line 10, PossibleGaussianFit: Algorithm 2 on Observed.
  virtual void runFitTest() = 0;
  virtual bool gaussianFits() const = 0;
  virtual void learnGaussian() = 0;   // lines 11-12
  virtual void learnHistogram() = 0;  // lines 14-15
  virtual void updateColorMap() = 0;  // line 17
  // Line 18, Valid(): a suitable object is found with the updated map.
  virtual bool colorValid() const = 0;
  virtual void removeColorFromMap() = 0;  // line 19
  // Line 15 over more objects than one (refinement.hpp): a valid histogram
  // is updated from the colour's other candidates that another colour needs
  // beside them, one at a time, while Time[Color] lasts. refinable(): the
  // colour just validated is a histogram and such a candidate is left;
  // refine() keeps the validated model and makes that candidate the target.
  virtual bool refinable() const = 0;
  virtual void refine() = 0;
  // The colour being learnt is valid already, and is being refined.
  virtual bool refining() const = 0;
  // A refined histogram that fails Valid() gives way to the validated one.
  virtual void revertRefinement() = 0;
  virtual void nextColor() = 0;     // line 25: i = i + 1
  virtual void writeResults() = 0;  // line 29

  // After learning (issue 27). operateAfterLearning(): the robot works on
  // rather than stopping at Done. beginOperating(): line 29's results are
  // written and the map-health monitor starts. planPatrol() walks to the
  // next patrol point (the world's test points, in turn), which
  // atPatrolPoint() says is reached and nextPatrolPoint() moves on from.
  virtual bool operateAfterLearning() const = 0;
  virtual void beginOperating() = 0;
  virtual void planPatrol() = 0;
  virtual bool atPatrolPoint() const = 0;
  virtual void nextPatrolPoint() = 0;
  // The monitor finds colours the light broke and automatic relearning is
  // on: beginRelearn() queues them (all of them for a global change) and
  // takes them out of the map, so localisation goes on with the rest.
  virtual bool mapNeedsRelearn() const = 0;
  virtual void beginRelearn() = 0;
  // Colours are queued to be learnt (by the operator, or beginRelearn()).
  virtual bool relearnPending() const = 0;
  // Colours not learnt (given up on when their Time[Color] ran out, or
  // never found after a relearning) are due another try: the wait doubles
  // after each try, from OperatingParams::retry_after_s. retryUnlearnt()
  // queues them.
  virtual bool retryDue() const = 0;
  virtual void retryUnlearnt() = 0;
};

}  // namespace autochroma::color_learning
