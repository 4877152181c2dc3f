// The Algorithm 1 machine's context on a robot: the HAL (camera, legs, clock),
// the planner (eqs. 5-7), the learner (Algorithm 2) and the colour map.
//
// The driver calls onFrame() with each camera frame before posting Frame, so
// that the machine's guards are plain questions about the latest frame.
// The pose comes from Monte Carlo localisation: odometry moves the particles,
// and the objects the map learnt so far lets it see (beacons, goals) correct
// them. This is the paper's bootstrap: each colour learnt helps localise, so
// the next target is reached more surely.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "color_learning/candidate_search.hpp"
#include "color_learning/color_learning_context.hpp"
#include "color_learning/neighbour_anchor.hpp"
#include "color_learning/relocalisation.hpp"
#include "color_learning/valid_check.hpp"
#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/joints.hpp"
#include "learning/color_learner.hpp"
#include "localization/particle_filter.hpp"
#include "perception/object_detector.hpp"
#include "planning/navigation.hpp"
#include "planning/planner.hpp"
#include "planning/stations.hpp"
#include "planning/target_pose.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::color_learning {

inline planning::WalkParams learningWalk() {
  planning::WalkParams w;
  w.heading_tolerance_rad = 0.08;
  return w;
}

struct ColorLearningParams {
  double time_per_color_s = 20.0;                 // Time[Color], "approximately 20 sec"
  double rotation_limit_rad = 6.283185307179586;  // Ang_th = 360 degrees
  int frames_per_pose = 5;          // "repeatedly extracts information from several images"
  size_t min_samples = 100;         // below this, Algorithm 2 has nothing to test
  double search_speed_radps = 0.5;  // rotating in place while searching
  // RequiredMotion(). The robot "stops with the region at the center of its
  // visual field": an object filling 0.6 of the view leaves it at 11 degrees
  // of heading error, the walk's default tolerance.
  planning::WalkParams walk = learningWalk();
  // Localisation during learning; off, the pose is dead reckoning alone.
  bool localize = true;
  localization::ParticleFilterParams filter = localization::leggedFilterParams();
  localization::PoseSigma start_sigma{0.05, 0.05, 0.05};  // the known start pose
  int min_landmark_region_px = 12;
  int min_region_px = 30;  // a predicted box smaller than this is no candidate
  // TargetRegionFound: this share of the predicted box is still unlabelled.
  double min_unlabeled_fraction = 0.5;
  // A needed neighbour colour must cover this many pixels around the box.
  int min_neighbour_px = 10;
  // TargetRegionFound: the best placement near the prediction must be this
  // uniform (RMS colour deviation, 8-bit units): a box straddling the object
  // and what is behind it is not a candidate.
  double max_region_sigma = 16.0;
  // Samples come from this central share of the found box's width and height.
  double sample_shrink = 0.7;
  // A floor is sampled only where its pixels' floor points lie this far
  // inside it, and as far from other floor paint and standing objects: the
  // pose is this uncertain (planning/floor_geometry.hpp).
  double floor_margin_m = 0.15;
  // And a floor is a candidate only with this many such pixels in view.
  size_t min_floor_px = 150;
  // Valid(): the colour segments its object and not the rest (valid_check.hpp).
  ValidParams valid;
  // Collecting gives up and plans again after this many frames in a row
  // without the candidate.
  int max_frames_without_candidate = 10;
  // TargetRegionFound: at least this share of the object's predicted box is
  // inside the image. A sliver at the border, glimpsed while walking, is too
  // little to learn from and too easily the wrong thing.
  double min_in_view_fraction = 0.8;
  // "Once it gets close to the target location, the robot searches for image
  // regions": candidates count only where the object is at most this factor
  // (plus margin) farther than from the target pose. From farther away it is
  // small, the prediction's error is large beside it, and the search slides
  // onto whatever unlabelled thing is next to it.
  double search_distance_factor = 1.5;
  double search_distance_margin_m = 0.3;
  // A floor's samples include the walls of its colour in view, less the
  // boxes, grown by this factor, of other standing objects before them.
  double wall_sample_exclusion = 1.5;
  // Standing objects nearer than the candidate by this much (beyond their
  // half depths) hide their boxes, grown by occluder_grow, from the search
  // and the samples (occluders.hpp).
  double occluder_margin_m = 0.05;
  double occluder_grow = 1.3;
  // A long wall is sampled at stations along it (planning/stations.hpp).
  planning::StationParams stations;
  CandidateSearchParams search;
  // A walk that has lost its pose turns to a known landmark (relocalisation.hpp).
  RelocaliseParams relocalise;
  // Refining a histogram from another object (refinement.hpp): at most this
  // many, and only where the placement's mean chroma lies within this
  // distance (8-bit units) of the colour's learnt mean, scaled with its
  // luminance. The band next to the one refined is as uniform and as
  // unlabelled, and its colour is not known yet: chroma tells them apart.
  int max_refinements = 2;
  double refine_max_chroma_distance = 20.0;
  AnchorParams anchor;  // a known neighbour moves the prediction (neighbour_anchor.hpp)
  vision::ColorMapParams map;
  learning::ColorLearnerParams learner;
  planning::ViewParams view;
  planning::RegionCheckParams region_check;
};

// What happened to one colour: what the report and telemetry show of it.
struct ColorRecord {
  double p_value = -1.0;      // of the last Algorithm 2 test; -1: never tested
  size_t samples = 0;         // pixels the last model was learnt from
  int attempts = 0;           // models learnt (a failed Valid() retries)
  int refinements = 0;        // other objects a valid histogram was updated from
  double learnt_at_s = -1.0;  // clock time when it was validated; -1: never
};

class RobotContext final : public ColorLearningContext {
 public:
  RobotContext(const planning::WorldModel& world, const planning::PlannerWeights& weights,
               const ColorLearningParams& params, hal::Camera& camera, hal::Locomotion& legs,
               const hal::Clock& clock, vision::ColorMap& map, const hal::Pose2D& start,
               uint64_t seed);

  // Integrates odometry, segments the frame with the current map and finds the
  // candidate region of the colour being learnt.
  void onFrame(const hal::Frame& frame);

  // ColorLearningContext.
  void chooseNextColor() override;
  bool colorChosen() const override { return color_ >= 0; }
  void beginColor() override;
  bool colorTimeExceeded() const override;
  void planTarget() override;
  bool targetRegionFound() const override { return found_; }
  void steer() override { walkTowardTarget(); }
  bool atTargetPose() const override;
  void startRotation() override;
  bool rotationExceeded() const override { return rotation_rad_ >= params_.rotation_limit_rad; }
  void stopMotion() override;
  void collectSamples() override;
  bool enoughSamples() const override;
  bool candidateLost() const override {
    return frames_without_candidate_ >= params_.max_frames_without_candidate;
  }
  bool stationSampled() const override;
  void nextStation() override;
  bool stationMissed() const override;
  void runFitTest() override;
  bool gaussianFits() const override { return fit_.p_value >= params_.learner.p_threshold; }
  void learnGaussian() override;
  void learnHistogram() override;
  void updateColorMap() override;
  bool colorValid() const override { return valid_; }
  void removeColorFromMap() override;
  bool refinable() const override;
  void refine() override;
  bool refining() const override { return refining_; }
  void revertRefinement() override;
  void nextColor() override;
  void writeResults() override;

  const hal::Pose2D& pose() const { return pose_; }
  // For traces: where the walk is heading, where the candidate should be in
  // the last frame, where it was found (and sampled), and that frame's labels.
  const hal::Pose2D& targetPose() const { return target_; }
  const planning::ImageBox& predictedBox() const { return predicted_; }
  const planning::ImageBox& sampleBox() const { return box_; }
  const vision::LabelImage& labels() const { return labels_; }
  // The particle filter's estimate behind pose(): covariance and spread.
  localization::PoseEstimate poseEstimate() const { return filter_.estimate(); }
  const localization::ParticleFilter& filter() const { return filter_; }
  // An operator's "relearn colour N": the colour's model is forgotten and it
  // is queued again, to be chosen at the next SelectColor. False for the
  // colour being learnt now (it is already being relearnt) or a bad index.
  bool requestRelearn(int color);
  // Landmarks seen in the last frame.
  std::span<const perception::Detection> detections() const { return detections_; }
  std::span<const localization::Landmark> landmarks() const { return detector_.landmarks(); }
  int currentColor() const { return color_; }
  int currentRegion() const { return region_; }
  // The stretches of the candidate being sampled, and the one walked to now.
  std::span<const planning::CandidateRegion> stations() const { return stations_; }
  size_t station() const { return station_; }
  size_t observedCount() const { return observed_.size(); }
  const std::vector<vision::ColorModel>& models() const { return models_; }
  const learning::GoodnessOfFitResult& lastFit() const { return fit_; }
  const ColorRecord& record(int color) const { return records_[static_cast<size_t>(color)]; }
  bool learnt(int color) const { return known_[static_cast<size_t>(color)]; }
  // Where writeResults() saves the map; empty: it saves nothing.
  void setOutputPath(std::string path) { output_path_ = std::move(path); }
  const std::string& lastError() const { return last_error_; }

 private:
  void walkTowardTarget();
  // Where a known neighbour stacked with the candidate shows, relative to its
  // prediction in the last frame; zero when none shows.
  ImageOffset neighbourShift(const planning::CandidateRegion& candidate,
                             const hal::CameraIntrinsics& camera) const;
  void noteLearnt();
  // TargetRegionFound: at the station being sampled, if the candidate has several.
  bool atStation(const planning::CandidateRegion& candidate) const;
  // The candidate regions a valid histogram of the colour may be refined from.
  std::vector<int> refinementTargets() const;

  const planning::WorldModel& world_;
  planning::Planner planner_;
  ColorLearningParams params_;
  hal::Camera& camera_;
  hal::Locomotion& legs_;
  const hal::Clock& clock_;
  vision::ColorMap& map_;
  base::Random rng_;

  hal::Pose2D pose_;
  std::vector<vision::ColorModel> models_;
  // Flags per colour, as arrays because the planner takes spans of bool and
  // std::vector<bool> has no bools to point at.
  std::array<bool, vision::kMaxColors> known_{};    // learnt and valid
  std::array<bool, vision::kMaxColors> pending_{};  // not yet attempted to the end
  std::array<ColorRecord, vision::kMaxColors> records_{};
  std::span<const bool> known() const { return {known_.data(), world_.colors.size()}; }
  std::span<const bool> pending() const { return {pending_.data(), world_.colors.size()}; }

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

  hal::Frame frame_;  // a copy: the driver may reuse its buffer
  vision::LabelImage labels_;
  vision::LabelImage search_labels_;              // labels_ less what stands before the candidate
  std::vector<vision::Color3> candidate_pixels_;  // of the candidate, in the last frame
  // Where the candidate should be in the last frame, from the world model, the
  // pose and the lens: the paper's Regions[Color][i] "dynamically modified by
  // the robot, based on its pose and geometric principles".
  planning::ImageBox predicted_;
  planning::ImageBox box_;
  // Where the candidate search last found the object, relative to the
  // prediction (image px): the visual feedback Valid() trusts over the pose.
  double feedback_dx_px_ = 0.0;
  double feedback_dy_px_ = 0.0;
  CandidateSearch search_;
  vision::RegionExtractor regions_;            // of the last frame, for Valid() and localisation
  std::vector<planning::Obstacle> obstacles_;  // in the walk's way
  // What may hide the floor: the ball too, which the walk pushes aside.
  std::vector<planning::Obstacle> occluders_;
  // Every region of the floor and the paint on it, candidates or not (lines).
  std::vector<planning::CandidateRegion> floor_paint_;
  perception::ObjectDetector detector_;
  localization::ParticleFilter filter_;
  localization::PoseEstimate estimate_;  // the filter's, at the last frame
  Relocaliser relocaliser_;
  std::vector<localization::Landmark> known_landmarks_;  // relocaliser_'s, kept to reuse
  std::vector<perception::Detection> detections_;
  std::vector<localization::LandmarkObservation> observations_;
  bool found_ = false;
  bool valid_ = false;

  // paintsTheRoom()'s scratch, per column: kept so a frame allocates nothing.
  std::vector<int> room_top_;

  std::vector<vision::Color3> observed_;
  int frames_collected_ = 0;
  int frames_without_candidate_ = 0;  // in a row, while collecting
  learning::GoodnessOfFitResult fit_;
  // Each colour's mean over the samples it was learnt from: refinement's
  // reference for which placement shows the colour.
  std::array<vision::Vec3, vision::kMaxColors> learnt_mean_{};
  // Refining the current colour: the model that passed Valid() and its
  // record, the regions
  // sampled or checked so far, and whether the map holds a refined model not
  // yet validated.
  bool refining_ = false;
  vision::ColorModel validated_model_;
  ColorRecord validated_record_;
  std::vector<int> refined_regions_;
  bool refinement_unvalidated_ = false;
  bool refinement_walk_ = false;  // the next target's walk is added to Time[Color]
  std::string output_path_;
  std::string last_error_;
};

}  // namespace autochroma::color_learning
