#include "color_learning/robot_context.hpp"

#include <algorithm>
#include <cmath>

#include "vision/color_map_file.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::color_learning {

RobotContext::RobotContext(const planning::WorldModel& world,
                           const planning::PlannerWeights& weights,
                           const ColorLearningParams& params, hal::Camera& camera,
                           hal::Locomotion& legs, const hal::Clock& clock, vision::ColorMap& map,
                           const hal::Pose2D& start, uint64_t seed)
    : world_(world),
      planner_(world, weights),
      params_(params),
      camera_(camera),
      legs_(legs),
      clock_(clock),
      map_(map),
      rng_(seed),
      pose_(start),
      models_(world.colors.size()) {
  std::fill_n(pending_.begin(), std::min(world.colors.size(), pending_.size()), true);
}

void RobotContext::onFrame(const hal::Frame& frame) {
  const hal::Odometry odo = legs_.readOdometry();
  pose_ = hal::compose(pose_, odo);
  if (rotating_) rotation_rad_ += std::abs(odo.dtheta_rad);

  frame_ = frame;
  vision::segmentAndExtract(frame_.view(), map_, labels_, regions_,
                            {.min_area_px = params_.min_region_px, .include_unlabeled = true});
  found_.reset();
  valid_ = false;
  if (color_ < 0) return;
  // A colour not yet learnt shows as unlabelled pixels; once learnt (Valid()),
  // as its own label.
  found_ = findCandidate(vision::kUnlabeled);
  const auto as_color = findCandidate(static_cast<vision::Label>(color_));
  valid_ = as_color.has_value();
}

std::optional<vision::Region> RobotContext::findCandidate(vision::Label label) const {
  if (region_ < 0) return std::nullopt;
  const planning::CandidateRegion& candidate = world_.regions[static_cast<size_t>(region_)];
  const planning::ExpectedView expected =
      planning::expectedView(candidate, pose_, camera_.intrinsics());
  for (const vision::Region& r : regions_.regions(label)) {  // largest first
    const double cx = r.x_min + r.width() / 2.0;
    if (!planning::plausibleRegion(expected, cx, r.width(), r.height(), params_.region_check)) {
      continue;
    }
    // A region that needs another colour must touch a region of it.
    bool neighbours_ok = true;
    for (planning::ColorIndex need : candidate.needs) {
      bool touches = false;
      for (const vision::Region& n : regions_.regions(static_cast<vision::Label>(need))) {
        touches = touches || (n.x_min <= r.x_max + 1 && r.x_min <= n.x_max + 1 &&
                              n.y_min <= r.y_max + 1 && r.y_min <= n.y_max + 1);
      }
      neighbours_ok = neighbours_ok && touches;
    }
    if (!neighbours_ok) continue;
    if (label != vision::kUnlabeled) {
      // Valid(): the learnt colour must cover most of the region.
      if (r.area_px < params_.valid_min_fraction * expected.width_px * expected.height_px) continue;
    }
    return r;
  }
  return std::nullopt;
}

void RobotContext::chooseNextColor() {
  const auto choice = planner_.bestColorToLearn(pose_, known(), pending());
  color_ = choice ? choice->color : -1;
  region_ = choice ? choice->region : -1;
}

void RobotContext::beginColor() {
  color_start_us_ = clock_.nowUs();
  rotation_rad_ = 0.0;
  rotating_ = false;
  observed_.clear();
  frames_collected_ = 0;
}

bool RobotContext::colorTimeExceeded() const {
  return static_cast<double>(clock_.nowUs() - color_start_us_) >= params_.time_per_color_s * 1e6;
}

void RobotContext::planTarget() {
  const int best = planner_.bestRegion(color_, pose_, known());
  if (best >= 0) region_ = best;
  target_ = planning::bestTargetPose(world_.regions[static_cast<size_t>(region_)], pose_,
                                     camera_.intrinsics(), world_.bounds, params_.view);
  observed_.clear();
  frames_collected_ = 0;
  walkTowardTarget();
}

void RobotContext::walkTowardTarget() {
  // RequiredMotion: turn toward the target, walk, then turn to face the object.
  const double dx = target_.x_m - pose_.x_m;
  const double dy = target_.y_m - pose_.y_m;
  const double distance = std::hypot(dx, dy);
  const double heading =
      distance > params_.pose_tolerance_m ? std::atan2(dy, dx) : target_.theta_rad;
  const double turn = hal::wrapAngle(heading - pose_.theta_rad);
  hal::WalkCommand cmd;
  cmd.omega_radps = std::clamp(2.0 * turn, -params_.turn_speed_radps, params_.turn_speed_radps);
  if (distance > params_.pose_tolerance_m && std::abs(turn) < 0.5)
    cmd.vx_mps = params_.walk_speed_mps;
  legs_.walk(cmd);
}

bool RobotContext::atTargetPose() const {
  return std::hypot(target_.x_m - pose_.x_m, target_.y_m - pose_.y_m) <= params_.pose_tolerance_m &&
         std::abs(hal::wrapAngle(target_.theta_rad - pose_.theta_rad)) <=
             params_.heading_tolerance_rad;
}

void RobotContext::startRotation() {
  rotating_ = true;
  legs_.walk(hal::WalkCommand{0.0, 0.0, params_.search_speed_radps});
}

void RobotContext::stopMotion() {
  rotating_ = false;
  legs_.stop();
}

void RobotContext::collectSamples() {
  if (!found_) return;
  // The candidate's unlabelled pixels within its box, less those near the
  // means of colours already known.
  std::vector<vision::Color3> region;
  for (int y = found_->y_min; y <= found_->y_max; ++y) {
    const uint8_t* px = frame_.pixel(found_->x_min, y);
    for (int x = found_->x_min; x <= found_->x_max; ++x, px += 3) {
      if (labels_.at(x, y) == vision::kUnlabeled) region.push_back({{px[0], px[1], px[2]}});
    }
  }
  const auto kept = learning::selectCandidatePixels(region, map_, models_, params_.learner);
  observed_.insert(observed_.end(), kept.begin(), kept.end());
  ++frames_collected_;
}

bool RobotContext::enoughSamples() const {
  return frames_collected_ >= params_.frames_per_pose && observed_.size() >= params_.min_samples;
}

void RobotContext::runFitTest() {
  learning::ColorLearnerParams p = params_.learner;
  const learning::LearnedColor tested = learning::learnColor(observed_, p, rng_);
  fit_ = tested.fit;
  // The policies without the test (AllGauss, AllHist) answer through p-values
  // that force their choice.
  if (p.policy == learning::ModelPolicy::kAllGauss) fit_.p_value = 1.0;
  if (p.policy == learning::ModelPolicy::kAllHist) fit_.p_value = 0.0;
}

void RobotContext::learnGaussian() {
  vision::GaussianModel g;
  g.add(observed_);
  models_[static_cast<size_t>(color_)] = g;
}

void RobotContext::learnHistogram() {
  vision::HistogramModel h(params_.learner.histogram_bins, params_.learner.smoothing);
  h.add(observed_);
  models_[static_cast<size_t>(color_)] = std::move(h);
}

void RobotContext::updateColorMap() {
  map_.update(models_, params_.map);
}

void RobotContext::removeColorFromMap() {
  models_[static_cast<size_t>(color_)] = std::monostate{};
  map_.remove(static_cast<vision::Label>(color_));
}

void RobotContext::nextColor() {
  if (color_ >= 0) {
    pending_[static_cast<size_t>(color_)] = false;
    known_[static_cast<size_t>(color_)] = vision::isLearnt(models_[static_cast<size_t>(color_)]);
  }
  color_ = -1;
  region_ = -1;
}

void RobotContext::writeResults() {
  if (output_path_.empty()) return;
  if (const auto saved = vision::saveColorMap(map_, output_path_); !saved)
    last_error_ = saved.error();
}

}  // namespace autochroma::color_learning
