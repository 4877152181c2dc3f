#include "free_space/free_space_robot.hpp"

#include <algorithm>
#include <cmath>

#include "freespace/laser_labeler.hpp"
#include "hal/frontends.hpp"

namespace autochroma::free_space {
namespace {

// `count` indices spread evenly over [first, first + size), starting at a
// fraction `phase` of one spacing: the views of one set come from all along
// its stretch of the route, and the seed moves which ones.
std::vector<size_t> spread(size_t first, size_t size, int count, double phase) {
  std::vector<size_t> out;
  if (size == 0 || count <= 0) return out;
  const double step = static_cast<double>(size) / count;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<size_t>(std::floor((k + phase) * step));
    const size_t index = first + std::min(i, size - 1);
    if (out.empty() || out.back() != index) out.push_back(index);
  }
  return out;
}

// The robot's pose from its laser's: the mount undone.
hal::Pose2D robotOfLaser(const hal::Pose2D& laser, const hal::Pose2D& mount) {
  const double theta = laser.theta_rad - mount.theta_rad;
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {laser.x_m - (c * mount.x_m - s * mount.y_m), laser.y_m - (s * mount.x_m + c * mount.y_m),
          hal::wrapAngle(theta)};
}

hal::Pose2D laserOfRobot(const hal::Pose2D& robot, const hal::Pose2D& mount) {
  return hal::compose(robot, {mount.x_m, mount.y_m, mount.theta_rad});
}

}  // namespace

FreeSpaceRobot::FreeSpaceRobot(hal::OmniCamera& camera, hal::RangeSensor& laser,
                               hal::Locomotion& wheels, Operator& op,
                               const FreeSpaceRobotParams& params)
    : camera_(camera),
      laser_(laser),
      wheels_(wheels),
      operator_(op),
      params_(params),
      bird_eye_(camera.intrinsics(), params.bird_eye),
      labeler_(std::make_unique<freespace::LaserLabeler>(bird_eye_, params.labeler)),
      scan_map_(params.scan_match) {}

FreeSpaceRobot::~FreeSpaceRobot() = default;

bool FreeSpaceRobot::sense() {
  const hal::Odometry odometry = wheels_.readOdometry();
  pose_ = hal::compose(pose_, odometry);
  dead_reckoning_ = hal::compose(dead_reckoning_, odometry);
  travelled_ += std::hypot(odometry.dx_m, odometry.dy_m);
  if (true_pose_) {
    const hal::Pose2D truth = true_pose_();
    if (!truth_origin_) truth_origin_ = truth;
    truth_now_ = relativePose(truth, *truth_origin_);
  }
  hal::RangeScan scan;
  while (laser_.read(scan)) {
    if (const std::string problem = hal::validateScan(scan); !problem.empty()) {
      laser_fault_ = true;
      laser_fault_reason_ = "a bad scan: " + problem;
      continue;
    }
    laser_fault_ = false;
    laser_fault_reason_.clear();
    // The scan corrects the prediction (the last correction and the odometry
    // since); the corrected pose is where the next prediction starts.
    if (params_.scan_matching) {
      const freespace::ScanMatch match =
          scan_map_.correct(scan, laserOfRobot(pose_, params_.laser_mount), travelled_);
      pose_ = robotOfLaser(match.pose, params_.laser_mount);
    }
    scans_.add(scan, laserOfRobot(pose_, params_.laser_mount),
               laserOfRobot(dead_reckoning_, params_.laser_mount), travelled_);
    if (truth_origin_)
      tracked_scans_.push_back(
          {{pose_, truth_now_, travelled_}, {dead_reckoning_, truth_now_, travelled_}});
  }
  // A laser gone quiet is as much a fault as one sending nonsense.
  if (!laser_.answering()) {
    laser_fault_ = true;
    laser_fault_reason_ = laser_.faultReason().empty() ? "not answering" : laser_.faultReason();
  }
  // Frames are asked for only when one is due: rendering or reading one
  // costs more than the rest of the cycle.
  latest_.reset();
  if (collecting_ && travelled_ >= next_capture_m_) latest_ = camera_.grab();
  if (latest_ && truth_) truth_(latest_truth_);
  return latest_.has_value();
}

void FreeSpaceRobot::startAttempt() {
  ++attempts_;
  // Every other attempt drives back: the robot is where the last one ended.
  reversed_ = attempts_ % 2 == 0;
  attempt_start_m_ = travelled_;
  operator_.restart(reversed_);
  const int wanted = (params_.train_views + params_.test_views) * params_.frames_per_view_kept;
  spacing_m_ = std::max(0.05, operator_.routeLength() / wanted);
  next_capture_m_ = travelled_ + spacing_m_ / 2;
}

void FreeSpaceRobot::resumeCollecting() {
  collecting_ = true;
}

void FreeSpaceRobot::drive() {
  wheels_.walk(operator_.command());
}

void FreeSpaceRobot::stopMotion() {
  wheels_.stop();
  collecting_ = false;
}

void FreeSpaceRobot::collectFrame() {
  if (!latest_ || travelled_ < next_capture_m_) return;
  KeptView kept;
  bird_eye_.remap(*latest_, kept.view);
  if (!latest_truth_.empty()) bird_eye_.remapLabels(latest_truth_, kept.truth, freespace::kUnknown);
  kept.pose = pose_;
  kept_dead_reckoning_.push_back(dead_reckoning_);
  if (truth_origin_)
    tracked_views_.push_back(
        {{pose_, truth_now_, travelled_}, {dead_reckoning_, truth_now_, travelled_}});
  kept.travelled_m = travelled_;
  const double along = travelled_ - attempt_start_m_;
  kept.route_m = reversed_ ? operator_.routeLength() - along : along;
  kept_.push_back(std::move(kept));
  // One spacing on, and never behind where the robot is now: after a pause
  // that moved it, frames do not come in a burst.
  next_capture_m_ = std::max(next_capture_m_ + spacing_m_, travelled_ + spacing_m_ / 2);
}

bool FreeSpaceRobot::enoughFrames() const {
  const int wanted = (params_.train_views + params_.test_views) * params_.frames_per_view_kept;
  return static_cast<int>(kept_.size()) >= wanted * attempts_;
}

bool FreeSpaceRobot::routeFinished() const {
  return operator_.finished();
}

void FreeSpaceRobot::labelFrames() {
  freespace::OccupancyGridParams grid_params;
  grid_params.size_m = params_.grid_size_m;
  grid_params.cell_m = params_.grid_cell_m;
  const auto labelWith = [&](const hal::Pose2D& pose, double travelled_m, freespace::ScanPose which,
                             cv::Mat& labels) {
    grid_params.x_min_m = pose.x_m - params_.grid_size_m / 2;
    grid_params.y_min_m = pose.y_m - params_.grid_size_m / 2;
    freespace::OccupancyGrid grid(grid_params);
    scans_.buildGrid(travelled_m, params_.scan_window_m, grid, which);
    labeler_->label(grid, pose, labels);
  };
  kept_dr_labels_.resize(kept_.size());
  std::vector<freespace::LabelledView> by_dead_reckoning;
  for (size_t i = 0; i < kept_.size(); ++i) {
    KeptView& kept = kept_[i];
    if (kept.labels.empty())
      labelWith(kept.pose, kept.travelled_m, freespace::ScanPose::kEstimate, kept.labels);
    if (!params_.compare_dead_reckoning || kept.truth.empty()) continue;
    if (kept_dr_labels_[i].empty())
      labelWith(kept_dead_reckoning_[i], kept.travelled_m, freespace::ScanPose::kDeadReckoning,
                kept_dr_labels_[i]);
    freespace::LabelledView v;
    v.labels = kept_dr_labels_[i];
    v.truth = kept.truth;
    by_dead_reckoning.push_back(std::move(v));
  }
  label_quality_dr_ = freespace::labelAgreement(by_dead_reckoning);
  // The first half of the route trains, the second tests: the test views are
  // "acquired elsewhere on the map" (seed 001, section 1).
  train_.clear();
  held_out_.clear();
  test_.clear();
  std::vector<KeptView> ordered = kept_;
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const KeptView& a, const KeptView& b) { return a.route_m < b.route_m; });
  size_t half = 0;
  while (half < ordered.size() && ordered[half].route_m < operator_.routeLength() / 2)
    ++half;
  const double phase = static_cast<double>((params_.seed * 0x9E3779B97F4A7C15ULL) >> 40) /
                       static_cast<double>(1ULL << 24);
  const std::vector<size_t> train = spread(0, half, params_.train_views, phase);
  for (size_t k = 0; k < train.size(); ++k) {
    // Every so many training views is held out, to choose the threshold on.
    const size_t every = params_.held_out_views > 0
                             ? std::max<size_t>(1, train.size() / params_.held_out_views)
                             : train.size() + 1;
    const bool held = params_.held_out_views > 0 && k % every == every / 2 &&
                      static_cast<int>(held_out_.size()) < params_.held_out_views;
    (held ? held_out_ : train_).push_back(ordered[train[k]]);
  }
  for (size_t i : spread(half, ordered.size() - half, params_.test_views, phase))
    test_.push_back(ordered[i]);
  label_quality_ = freespace::labelAgreement(kept_);
}

bool FreeSpaceRobot::enoughLabelledPixels() const {
  size_t free = 0;
  for (const KeptView& v : train_)
    free += static_cast<size_t>(cv::countNonZero(v.labels == freespace::kFree));
  return free >= params_.min_free_pixels && !test_.empty();
}

void FreeSpaceRobot::train() {
  if (preloaded_) {
    trained_ = classifier_.trained();
    train_error_ = trained_ ? "" : "the loaded model is empty";
    return;
  }
  freespace::TrainerSettings settings = params_.trainer;
  settings.seed = params_.seed + static_cast<uint64_t>(attempts_);
  const base::Status status = classifier_.train(train_, held_out_, bird_eye_.validMask(), settings);
  trained_ = status.ok();
  train_error_ = trained_ ? "" : status.error();
}

void FreeSpaceRobot::validate() {
  test_scores_ = trained_ ? classifier_.score(test_, bird_eye_.validMask()) : freespace::Scores{};
}

bool FreeSpaceRobot::modelValid() const {
  return trained_ && test_scores_.laser.f() >= params_.min_valid_f;
}

bool FreeSpaceRobot::attemptsLeft() const {
  return attempts_ < params_.max_attempts;
}

void FreeSpaceRobot::publish() {
  if (publisher_) publisher_(classifier_, test_);
}

PoseErrors FreeSpaceRobot::poseErrors() const {
  std::vector<PosePair> views, scans;
  for (const Tracked& t : tracked_views_)
    views.push_back(t.estimate);
  for (const Tracked& t : tracked_scans_)
    scans.push_back(t.estimate);
  return free_space::poseErrors(views, scans, params_.scan_window_m);
}

PoseErrors FreeSpaceRobot::deadReckoningPoseErrors() const {
  std::vector<PosePair> views, scans;
  for (const Tracked& t : tracked_views_)
    views.push_back(t.dead_reckoning);
  for (const Tracked& t : tracked_scans_)
    scans.push_back(t.dead_reckoning);
  return free_space::poseErrors(views, scans, params_.scan_window_m);
}

void FreeSpaceRobot::writeResults() {
  if (writer_) writer_(modelValid());
}

}  // namespace autochroma::free_space
