// The free-space machine's context on a robot with an omnidirectional camera,
// a laser and wheels (seed 001's P2DX): it drives where its operator says,
// keeps the laser scans and, every so far along, an omni frame as a bird-eye
// view; labels the views from the scans taken near each; trains a classifier
// on the labelled free pixels; and scores it on views from elsewhere.
//
// The pose is odometry corrected by matching each laser scan against a local
// map of the scans before it (freespace/scan_match_map.hpp), or dead
// reckoning alone with `scan_matching` off: nothing here knows where the
// robot really is. Ground truth, where a simulator has it, comes in through
// `TruthSource` and `TruePoseSource` and is used only to report how good the
// laser's labels, the pose and the model are.
#pragma once

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "free_space/free_space_context.hpp"
#include "free_space/pose_error.hpp"
#include "freespace/bird_eye.hpp"
#include "freespace/laser_labeler_params.hpp"
#include "freespace/occupancy_grid.hpp"
#include "freespace/scan_history.hpp"
#include "freespace/scan_match_map.hpp"
#include "freespace/trainer.hpp"
#include "hal/joints.hpp"
#include "hal/omni_camera.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {
class LaserLabeler;
}  // namespace autochroma::freespace

namespace autochroma::free_space {

// Who decides where to drive: the paper tele-operated its robot.
class Operator {
 public:
  virtual ~Operator() = default;
  // Starts again: from the beginning of the route, or, reversed, from its end
  // back to its beginning (where the last drive left the robot).
  virtual void restart(bool reversed) = 0;
  virtual hal::WalkCommand command() = 0;
  virtual bool finished() const = 0;
  // How far the whole route is, so frames can be spaced along it.
  virtual double routeLength() const = 0;
};

struct FreeSpaceRobotParams {
  freespace::BirdEyeParams bird_eye;
  double grid_size_m = 12.0;  // centred on each view: the laser reaches 8 m, the view 4 m
  double grid_cell_m = 0.01;  // a wall's cell marks its floor edge obstacle: keep it thin
  hal::Pose2D laser_mount{0.14, 0.0, 0.0};  // robot frame
  double scan_window_m = 1.0;               // of driving either side of a view
  // Odometry corrected by scan matching; off: dead reckoning alone.
  bool scan_matching = true;
  freespace::LocalScanMapParams scan_match;
  freespace::LaserLabelerParams labeler;
  // Also label every view from dead reckoning alone, where there is ground
  // truth, and score those labels (labelQualityDeadReckoning): a comparison
  // on the same drive, at twice the labelling cost.
  bool compare_dead_reckoning = false;
  int train_views = 14;  // the paper's 14 and 14
  int test_views = 14;
  int held_out_views = 4;        // of the training views, to choose the threshold
  int frames_per_view_kept = 2;  // frames kept per view needed, to choose among
  size_t min_free_pixels = 2000;
  double min_valid_f = 0.5;  // below: collect again, while attempts are left
  int max_attempts = 2;
  uint64_t seed = 1;
  freespace::TrainerSettings trainer;
};

using KeptView = freespace::LabelledView;

// Where an implementation with ground truth gives the labels of the frame
// just grabbed (omni image size, CV_8UC1: kFree, kObstacle, kUnknown).
using TruthSource = std::function<void(cv::Mat& omni_truth)>;
// Where an implementation with ground truth says the robot's centre really
// is, now: only for reporting the pose's error, never for labelling.
using TruePoseSource = std::function<hal::Pose2D()>;
// Where the learnt model goes: telemetry, a file.
using Publisher = std::function<void(const freespace::FreeSpaceClassifier&,
                                     const std::vector<KeptView>& test_views)>;

class FreeSpaceRobot final : public FreeSpaceContext {
 public:
  FreeSpaceRobot(hal::OmniCamera& camera, hal::RangeSensor& laser, hal::Locomotion& wheels,
                 Operator& op, const FreeSpaceRobotParams& params);
  ~FreeSpaceRobot() override;

  void setTruthSource(TruthSource truth) { truth_ = std::move(truth); }
  // The true pose is read at every odometry update while it is set.
  void setTruePoseSource(TruePoseSource true_pose) { true_pose_ = std::move(true_pose); }
  void setPublisher(Publisher publisher) { publisher_ = std::move(publisher); }
  void setResultWriter(std::function<void(bool ok)> writer) { writer_ = std::move(writer); }
  // A camera-only robot: Training keeps this model instead of fitting one;
  // the laser's labels (where a simulator still has a laser) only score it.
  void useModel(freespace::FreeSpaceClassifier model) {
    classifier_ = std::move(model);
    preloaded_ = true;
  }

  // One control cycle's sensing: odometry, the laser, the camera. True when a
  // new omni frame arrived (the driver then posts Frame).
  bool sense();
  bool laserFault() const { return laser_fault_; }
  // Why, while laserFault(): the scan's problem or what the laser says.
  const std::string& laserFaultReason() const { return laser_fault_reason_; }

  // FreeSpaceContext.
  void startAttempt() override;
  void resumeCollecting() override;
  void drive() override;
  void collectFrame() override;
  bool enoughFrames() const override;
  bool routeFinished() const override;
  void stopMotion() override;
  void labelFrames() override;
  bool enoughLabelledPixels() const override;
  void train() override;
  void validate() override;
  bool modelValid() const override;
  bool attemptsLeft() const override;
  void publish() override;
  void writeResults() override;

  // Results, for reports and tests.
  const std::vector<KeptView>& trainingViews() const { return train_; }
  const std::vector<KeptView>& heldOutViews() const { return held_out_; }
  const std::vector<KeptView>& testViews() const { return test_; }
  const freespace::FreeSpaceClassifier& classifier() const { return classifier_; }
  // Hands the model over at the end of a run (the robot keeps none).
  freespace::FreeSpaceClassifier takeClassifier() { return std::move(classifier_); }
  const freespace::Scores& testScores() const { return test_scores_; }
  const freespace::Scores& labelQuality() const { return label_quality_; }
  // With compare_dead_reckoning and ground truth: the labels dead reckoning
  // alone would have given.
  const freespace::Scores& labelQualityDeadReckoning() const { return label_quality_dr_; }
  // With a TruePoseSource: the estimate's errors, and dead reckoning's.
  PoseErrors poseErrors() const;
  PoseErrors deadReckoningPoseErrors() const;
  // How the scans matched (all refused with scan_matching off).
  const freespace::ScanMatchCounts& scanMatchCounts() const { return scan_map_.counts(); }
  const freespace::BirdEyeView& birdEye() const { return bird_eye_; }
  const std::string& trainError() const { return train_error_; }
  const hal::Pose2D& pose() const { return pose_; }
  const hal::Pose2D& deadReckoningPose() const { return dead_reckoning_; }
  double travelled() const { return travelled_; }
  int attempts() const { return attempts_; }

 private:
  hal::OmniCamera& camera_;
  hal::RangeSensor& laser_;
  hal::Locomotion& wheels_;
  Operator& operator_;
  FreeSpaceRobotParams params_;
  freespace::BirdEyeView bird_eye_;
  // Held apart: its header's label constants stay out of this one's users.
  std::unique_ptr<freespace::LaserLabeler> labeler_;
  freespace::ScanHistory scans_;
  freespace::LocalScanMap scan_map_;
  TruthSource truth_;
  TruePoseSource true_pose_;
  Publisher publisher_;
  std::function<void(bool)> writer_;

  hal::Pose2D pose_;            // the estimate: scan-matched, or dead reckoning
  hal::Pose2D dead_reckoning_;  // odometry alone, for comparison
  double travelled_ = 0.0;
  // With a TruePoseSource: the truth, from where the drive started, beside
  // each scan's and each kept view's estimate and dead reckoning.
  std::optional<hal::Pose2D> truth_origin_;
  hal::Pose2D truth_now_;
  struct Tracked {
    PosePair estimate;
    PosePair dead_reckoning;
  };
  std::vector<Tracked> tracked_scans_, tracked_views_;
  std::optional<hal::Frame> latest_;
  cv::Mat latest_truth_;
  bool laser_fault_ = false;
  std::string laser_fault_reason_;
  bool collecting_ = false;
  double spacing_m_ = 0.3;
  double attempt_start_m_ = 0.0;  // odometer at the start of this attempt
  bool reversed_ = false;         // this attempt drives the route backwards
  double next_capture_m_ = 0.0;
  std::vector<KeptView> kept_;
  std::vector<hal::Pose2D> kept_dead_reckoning_;  // beside kept_
  std::vector<cv::Mat> kept_dr_labels_;           // beside kept_, with compare_dead_reckoning
  std::vector<KeptView> train_, held_out_, test_;
  freespace::FreeSpaceClassifier classifier_;
  freespace::Scores test_scores_;
  freespace::Scores label_quality_;
  freespace::Scores label_quality_dr_;
  std::string train_error_;
  bool trained_ = false;
  bool preloaded_ = false;
  int attempts_ = 0;
};

}  // namespace autochroma::free_space
