// The Algorithm 1 machine's context on a robot: a thin adapter between the
// machine's questions and actions and the firmware modules that answer them.
//  - perception::LandmarkLocaliser: each frame segmented with the colour map,
//    the landmarks it shows detected, the particle filter moved by odometry
//    and corrected by them (off, dead reckoning). This is the paper's
//    bootstrap: each colour learnt helps localise, so the next target is
//    reached more surely.
//  - perception::CandidateTracker: TargetRegionFound, the samples and Valid().
//  - learning:: the learner (Algorithm 2, the Gaussian or histogram) and the
//    ColorLedger, which holds every colour's model, builds the map from them
//    and keeps what the report shows.
//  - planning:: the planner (eqs. 5-7), target poses, stations and the walk.
// What is left here is Algorithm 1's own bookkeeping: the colour and region
// being learnt, Time[Color] and Ang_th, the stations walked, Observed, and
// the refinement's progress.
//
// The driver (runner.hpp) calls onFrame() with each camera frame before posting
// Frame, so that the machine's guards are plain questions about the latest frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "base/random.hpp"
#include "color_learning/color_learning_context.hpp"
#include "color_learning/color_learning_params.hpp"
#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/joints.hpp"
#include "learning/color_learner.hpp"
#include "learning/color_ledger.hpp"
#include "learning/goodness_of_fit.hpp"
#include "learning/map_health.hpp"
#include "localization/particle_filter.hpp"
#include "perception/candidate_tracker.hpp"
#include "perception/expected_pixels.hpp"
#include "perception/landmark_localiser.hpp"
#include "perception/recovery_procedure.hpp"
#include "perception/relocalisation.hpp"
#include "planning/planner.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"

namespace autochroma::color_learning {

// What happened to one colour (learning/color_ledger.hpp).
using ColorRecord = learning::ColorRecord;

class RobotContext final : public ColorLearningContext {
 public:
  // `map` must be over world.colors; it is built from the ledger's models
  // from now on. `params` must be valid by construction (the code sets them,
  // the parameter table bounds what an operator may change) and the camera's
  // intrinsics come from a checked world or robot file: asserted.
  RobotContext(const planning::WorldModel& world, const planning::PlannerWeights& weights,
               const ColorLearningParams& params, hal::Camera& camera, hal::Locomotion& legs,
               const hal::Clock& clock, vision::ColorMap& map, const hal::Pose2D& start,
               uint64_t seed);

  // Integrates odometry, segments the frame with the current map, localises
  // and finds the candidate region of the colour being learnt.
  void onFrame(const hal::Frame& frame);

  // ColorLearningContext.
  void chooseNextColor() override;
  bool colorChosen() const override { return color_ >= 0; }
  void beginColor() override;
  bool colorTimeExceeded() const override;
  void planTarget() override;
  bool targetRegionFound() const override { return tracker_.found(); }
  void steer() override { walkTowardTarget(); }
  bool atTargetPose() const override;
  void startRotation() override;
  bool rotationExceeded() const override { return rotation_rad_ >= params_.rotation_limit_rad; }
  void stopMotion() override;
  bool poseUncertain() const override;
  void beginRelocalising() override;
  void relocalise() override;
  bool poseFixed() const override { return recovery_.fixed(); }
  bool relocalisationFailed() const override { return recovery_.failed(); }
  void collectSamples() override;
  bool enoughSamples() const override;
  bool candidateLost() const override {
    return frames_without_candidate_ >= params_.max_frames_without_candidate;
  }
  bool stationSampled() const override;
  void nextStation() override { ++station_; }
  bool stationMissed() const override;
  void runFitTest() override;
  bool gaussianFits() const override { return learning::gaussianFits(fit_, params_.learner); }
  void learnGaussian() override;
  void learnHistogram() override;
  void updateColorMap() override { ledger_.publish(); }
  // Valid() of the latest frame, evaluated when the machine asks
  // (perception/candidate_tracker.hpp).
  bool colorValid() const override { return tracker_.valid(); }
  void removeColorFromMap() override;
  bool refinable() const override;
  void refine() override;
  bool refining() const override { return refining_; }
  void revertRefinement() override;
  void nextColor() override;
  void writeResults() override;
  bool operateAfterLearning() const override { return params_.operating.enabled; }
  void beginOperating() override;
  void planPatrol() override;
  bool atPatrolPoint() const override;
  void nextPatrolPoint() override;
  bool mapNeedsRelearn() const override;
  void beginRelearn() override;
  bool relearnPending() const override;
  bool retryDue() const override;
  void retryUnlearnt() override;

  const hal::Pose2D& pose() const { return pose_; }
  // For traces: where the walk is heading, where the candidate should be in
  // the last frame, where it was found (and sampled), and that frame's labels.
  const hal::Pose2D& targetPose() const { return target_; }
  const planning::ImageBox& predictedBox() const { return tracker_.predictedBox(); }
  const planning::ImageBox& sampleBox() const { return tracker_.sampleBox(); }
  const vision::LabelImage& labels() const { return localiser_.labels(); }
  // The particle filter's estimate behind pose(): covariance and spread.
  localization::PoseEstimate poseEstimate() const { return localiser_.estimate(); }
  const localization::ParticleFilter& filter() const { return localiser_.filter(); }
  // The last geometric recovery's fit (perception/geometric_recovery.hpp).
  const perception::RecoveryFit& recoveryFit() const { return recovery_.fit(); }
  // An operator's "relearn colour N": the colour's model is forgotten and it
  // is queued again, to be chosen at the next SelectColor. False for the
  // colour being learnt now (it is already being relearnt) or a bad index.
  bool requestRelearn(int color);
  // After learning (issue 27): the map-health monitor's latest figures,
  // updated every frame, and the operator's controls over relearning.
  const learning::MapHealthReport& mapHealth() const { return health_report_; }
  bool autoRelearn() const { return auto_relearn_; }
  void setAutoRelearn(bool on) { auto_relearn_ = on; }
  // Relearnings started since the run began (automatic or the operator's),
  // and what the last one queued.
  int relearnCount() const { return relearn_count_; }
  struct Relearning {
    double at_s = 0.0;
    std::vector<int> colors;  // queued to be learnt again
    bool global = false;      // every colour, for a change of the whole light
    bool by_operator = false;
    bool retry = false;  // colours not learnt, tried again (retryUnlearnt)
  };
  const Relearning& lastRelearning() const { return last_relearning_; }
  // The operator's "relearn what the light broke": the colours the monitor
  // finds failed, or every learnt colour when it finds none or a global
  // change. Returns how many were queued; the machine then gets Relearn.
  int requestRelearnChanged();
  // Colours validated in an earlier run, known from the start of this one
  // (before the machine starts), and the map built from them. An error, and
  // nothing changed, for a colour index outside the world, one given twice,
  // or a model not learnt.
  base::Status restore(std::span<const learning::RestoredColor> colors);
  // The next BestColorToLearn (only that one) is planned as if the robot
  // stood at `pose`: where an interrupted run stood at its last validation,
  // so that a resumed run takes the colour that run would have taken next.
  void planNextColorFrom(const hal::Pose2D& pose) { plan_from_ = pose; }
  // Every colour's model, record and validated state, for the state directory.
  const learning::ColorLedger& ledger() const { return ledger_; }
  // Landmarks seen in the last frame.
  std::span<const perception::Detection> detections() const { return localiser_.detections(); }
  std::span<const localization::Landmark> landmarks() const { return localiser_.landmarks(); }
  int currentColor() const { return color_; }
  int currentRegion() const { return region_; }
  // The stretches of the candidate being sampled, and the one walked to now.
  std::span<const planning::CandidateRegion> stations() const { return stations_; }
  size_t station() const { return station_; }
  size_t observedCount() const { return observed_.size(); }
  const std::vector<vision::ColorModel>& models() const { return ledger_.models(); }
  // The last Algorithm 2 result; the baselines run none (it is left untouched).
  const learning::GoodnessOfFitResult& lastFit() const { return fit_; }
  const ColorRecord& record(int color) const { return ledger_.record(color); }
  bool learnt(int color) const { return ledger_.isKnown(color); }
  // Where writeResults() saves the map; empty: it saves nothing.
  void setOutputPath(std::string path) { output_path_ = std::move(path); }
  const std::string& lastError() const { return last_error_; }

 private:
  void walkTowardTarget();
  // TargetRegionFound: at the station being sampled, if the candidate has several.
  bool atStation(const planning::CandidateRegion& candidate) const;
  // The candidate regions a valid histogram of the colour may be refined from.
  std::vector<int> refinementTargets() const;
  double nowS() const { return static_cast<double>(clock_.nowUs()) * 1e-6; }
  // The map-health monitor: this frame's evidence, and a colour known anew
  // (validated, refined or restored) measured afresh.
  void watchMapHealth();
  void colorKnown(int color);
  // Queues `colors` to be relearnt and takes them out of the map and the
  // monitor; records the relearning.
  // Returns how many were queued.
  int relearn(std::vector<int> colors, bool global, bool by_operator, bool retry = false);

  const planning::WorldModel& world_;
  planning::Planner planner_;
  ColorLearningParams params_;
  hal::Camera& camera_;
  hal::Locomotion& legs_;
  const hal::Clock& clock_;
  base::Random rng_;  // Algorithm 2's draws

  perception::LandmarkLocaliser localiser_;
  perception::CandidateTracker tracker_;
  learning::ColorLedger ledger_;
  perception::Relocaliser relocaliser_;
  perception::RecoveryProcedure recovery_;
  bool recovered_for_target_ = false;  // one recovery per planned target
  // After a recovery without a fit, none more for this colour: the same
  // views would be taken again from about the same place, for seconds each.
  bool recovery_failed_for_color_ = false;
  std::vector<localization::Landmark> known_landmarks_;  // relocaliser_'s, kept to reuse
  std::vector<planning::Obstacle> obstacles_;            // in the walk's way

  hal::Frame frame_;  // a copy: the driver may reuse its buffer
  hal::Pose2D pose_;
  localization::PoseEstimate estimate_;  // the filter's, at the last frame

  int color_ = -1;
  int region_ = -1;
  hal::Pose2D target_;
  // The candidate's sampling stations; Observed gathers over all of them.
  std::vector<planning::CandidateRegion> stations_;
  size_t station_ = 0;
  size_t walked_station_ = 0;  // the last station whose walk Time[Color] allows for
  hal::Pose2D first_view_;     // station 0's target: a floor's later views turn from it
  int64_t color_start_us_ = 0;
  int timed_color_ = -1;            // the colour color_start_us_ belongs to
  double walk_allowance_s_ = -1.0;  // added to Time[Color]; unset until the first target
  bool rotating_ = false;
  double rotation_rad_ = 0.0;

  std::vector<vision::Color3> observed_;
  int frames_collected_ = 0;
  // Whether the body moved less than a still robot's bound since the last
  // frame (odometry): samples are taken only then.
  bool body_still_ = true;
  int64_t last_frame_us_ = -1;
  int frames_without_candidate_ = 0;  // in a row, while collecting
  learning::GoodnessOfFitResult fit_;
  // Refining the current colour (valid already): the regions sampled or
  // checked so far, the first (learnt from, not refined from) among them.
  bool refining_ = false;
  std::vector<int> refined_regions_;
  bool refinement_walk_ = false;  // the next target's walk is added to Time[Color]
  std::string output_path_;
  std::string last_error_;
  std::optional<hal::Pose2D> plan_from_;  // planNextColorFrom()
  learning::MapHealthMonitor health_;
  learning::MapHealthReport health_report_;
  std::vector<perception::ColorEvidence> evidence_;
  // What each colour was last learnt from (Observed, kept; refinements
  // added): the monitor's reference.
  std::vector<std::vector<vision::Color3>> learnt_from_;
  // Colours requeued after a global change whose old model is still in the
  // map (ColorLedger::requeue), and the labels the candidate search sees
  // for such a colour: its own old label as unlabelled.
  std::vector<bool> stale_;
  vision::LabelImage unstale_labels_;
  bool monitoring_ = false;  // from the first Operating on
  bool patrolling_ = false;  // in Patrolling (from planPatrol to the next SelectColor)
  int frames_since_evidence_ = 0;
  size_t patrol_point_ = 0;
  int64_t patrol_leg_start_us_ = 0;
  double patrol_leg_allowance_s_ = 0.0;
  double retry_at_s_ = -1.0;   // when the colours not learnt are tried again
  double retry_wait_s_ = 0.0;  // the wait before that try
  bool auto_relearn_ = true;
  int relearn_count_ = 0;
  Relearning last_relearning_;
};

}  // namespace autochroma::color_learning
