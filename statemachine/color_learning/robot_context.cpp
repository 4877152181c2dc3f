#include "color_learning/robot_context.hpp"

#include <algorithm>
#include <cmath>

#include "learning/color_learner.hpp"
#include "learning/model_draws.hpp"
#include "perception/landmarks.hpp"
#include "perception/refinement_targets.hpp"
#include "planning/navigation.hpp"
#include "planning/stations.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma::color_learning {
namespace {

// Below these a body counts as still (odometry per second): a standing
// robot's encoders and legs report noise well under them, a decelerating
// wheeled base well over.
constexpr double kStillSpeedMps = 0.02;
constexpr double kStillTurnRadps = 0.05;

// The filter keeps its particles on the world's field, whatever the params
// say: with the lab's 6 x 4 m a corridor's far end drew the off-field penalty
// and kidnap samples came only from the lab's rectangle.
localization::ParticleFilterParams onField(localization::ParticleFilterParams p,
                                           const planning::FieldBounds& field) {
  p.bounds = field;
  return p;
}

}  // namespace

RobotContext::RobotContext(const planning::WorldModel& world,
                           const planning::PlannerWeights& weights,
                           const ColorLearningParams& params, hal::Camera& camera,
                           hal::Locomotion& legs, const hal::Clock& clock, vision::ColorMap& map,
                           const hal::Pose2D& start, uint64_t seed)
    : world_(world),
      planner_(world, weights, camera.intrinsics(), params.view),
      params_(params),
      camera_(camera),
      legs_(legs),
      clock_(clock),
      rng_(seed),
      localiser_(perception::buildLandmarkTable(world), camera.intrinsics(),
                 onField(params.filter, world.bounds), {params.min_landmark_region_px, {}}),
      tracker_(world, params.candidate, params.view),
      ledger_(world.colors.size(), map, params.map),
      relocaliser_(params.relocalise),
      recovery_(world, camera.intrinsics(), params.recovery),
      obstacles_(planning::obstaclesOf(world)),
      pose_(start),
      health_(world.colors.size(), params.operating.health, seed * 7 + 1),
      learnt_from_(world.colors.size()),
      stale_(world.colors.size(), false) {
  auto_relearn_ = params_.operating.auto_relearn;
  // A wheeled base's planner turns and drives where a legged one side-steps.
  params_.walk.side_steps = params_.walk.side_steps && legs.movesSideways();
  localiser_.start(start, params_.start_sigma);
}

void RobotContext::onFrame(const hal::Frame& frame) {
  const hal::Odometry odo = legs_.readOdometry();
  // A body with inertia (a wheeled base decelerating after the stop) is
  // still moving for a few frames once the machine has stopped it; its
  // frames are blurred and the candidate's box is where it was, so they are
  // not sampled. A legged robot stops within a frame and loses none.
  if (last_frame_us_ >= 0 && frame.timestamp_us > last_frame_us_) {
    const double dt_s = static_cast<double>(frame.timestamp_us - last_frame_us_) * 1e-6;
    body_still_ = std::hypot(odo.dx_m, odo.dy_m) <= kStillSpeedMps * dt_s &&
                  std::abs(odo.dtheta_rad) <= kStillTurnRadps * dt_s;
  }
  last_frame_us_ = frame.timestamp_us;
  if (rotating_) rotation_rad_ += std::abs(odo.dtheta_rad);

  frame_ = frame;
  localiser_.segment(frame_.view(), ledger_.map());
  if (params_.localize) {
    // The landmarks the colours learnt so far show correct the odometry.
    localiser_.predict(odo);
    localiser_.correct(camera_.pose(), frame.timestamp_us);
    estimate_ = localiser_.estimate();
    pose_ = estimate_.pose;
  } else {
    pose_ = hal::compose(pose_, params_.filter.motion.calibrated(odo));
  }
  perception::CandidateTarget target;
  if (color_ >= 0 && region_ >= 0) {
    target.region = region_;
    target.color = color_;
    target.known = ledger_.known();
    target.at_station = atStation(world_.regions[static_cast<size_t>(region_)]);
    if (refining_) target.refine_reference = ledger_.learntMean(color_);
  }
  // A colour relearnt after a global change keeps its old model in the map
  // until a new one is learnt; the candidate search must see what that
  // model still labels as unlabelled, as it would a colour not yet learnt.
  const vision::LabelImage* labels = &localiser_.labels();
  if (color_ >= 0 && stale_[static_cast<size_t>(color_)]) {
    unstale_labels_ = localiser_.labels();
    const auto own = static_cast<vision::Label>(color_);
    for (int y = 0; y < unstale_labels_.height(); ++y) {
      for (int x = 0; x < unstale_labels_.width(); ++x) {
        if (unstale_labels_.at(x, y) == own) unstale_labels_.at(x, y) = vision::kUnlabeled;
      }
    }
    labels = &unstale_labels_;
  }
  tracker_.track(
      {frame_, *labels, localiser_.regions(), pose_, camera_.intrinsics(), camera_.pose()}, target);
  watchMapHealth();
}

bool RobotContext::atStation(const planning::CandidateRegion& candidate) const {
  if (stations_.size() < 2) return true;
  // A floor's turned views count only once turned to their heading, or
  // wherever the search turns when one showed too little of it.
  if (candidate.on_floor) {
    return station_ == 0 || rotating_ ||
           std::abs(hal::wrapAngle(pose_.theta_rad - target_.theta_rad)) <=
               params_.stations.floor_view_tolerance_rad;
  }
  // A station of a long wall counts only from in front of it: from the last
  // one the wall is still in view.
  return std::hypot(pose_.x_m - target_.x_m, pose_.y_m - target_.y_m) <= params_.stations.reach_m;
}

void RobotContext::chooseNextColor() {
  patrolling_ = false;
  // Relearning after a change of light, a colour found broken since is
  // taken in the planner's order with the rest.
  if (monitoring_ && auto_relearn_) {
    if (std::vector<int> failed = health_.failedColors(); !failed.empty())
      relearn(std::move(failed), false, false);
  }
  const hal::Pose2D from = plan_from_.value_or(pose_);
  plan_from_.reset();
  const auto choice = planner_.bestColorToLearn(from, ledger_.known(), ledger_.pending());
  color_ = choice ? choice->color : -1;
  region_ = choice ? choice->region : -1;
}

void RobotContext::beginColor() {
  // Time[Color] and the rotation count start once per colour (lines 2, 26):
  // re-entering the colour after a pause or a fault resumes them.
  if (timed_color_ != color_) {
    timed_color_ = color_;
    color_start_us_ = clock_.nowUs();
    walk_allowance_s_ = -1.0;
    rotation_rad_ = 0.0;
    refining_ = false;
    refined_regions_.clear();
    recovery_failed_for_color_ = false;
  }
  rotating_ = false;
  observed_.clear();
  station_ = 0;
  frames_collected_ = 0;
  frames_without_candidate_ = 0;
}

bool RobotContext::colorTimeExceeded() const {
  const double allowed_s = params_.time_per_color_s + std::max(walk_allowance_s_, 0.0);
  return static_cast<double>(clock_.nowUs() - color_start_us_) >= allowed_s * 1e6;
}

void RobotContext::planTarget() {
  // A later station walks on with Observed kept; anything else starts the
  // candidate afresh.
  if (station_ == 0) {
    // Refining, the target is the candidate refine() chose.
    const int best = refining_ ? -1 : planner_.bestRegion(color_, pose_, ledger_.known());
    if (best >= 0) region_ = best;
    stations_ = planning::samplingStations(world_.regions[static_cast<size_t>(region_)], pose_,
                                           camera_.intrinsics(), world_.bounds, params_.view,
                                           params_.stations);
    observed_.clear();
  }
  if (station_ > 0 && stations_[station_].on_floor) {
    // A floor's views turn from the heading that faces into it, where the
    // robot stands (walking back to where the first view stood, inside a
    // goal, ran into its side wall until Time[Color] was up).
    target_ = {pose_.x_m, pose_.y_m,
               planning::floorViewHeading(first_view_.theta_rad, station_, stations_.size(),
                                          params_.stations)};
  } else {
    target_ = planning::bestTargetPose(
        stations_[station_], pose_, camera_.intrinsics(), world_.bounds,
        planning::stationView(params_.view, stations_.size() > 1, params_.stations),
        world_.regions);
    if (station_ == 0) first_view_ = target_;
  }
  // Time[Color] bounds the search for a colour, not the walk to it: the
  // first target's walk is added, so a goal at the field's far end (4 m, 20 s
  // at walking speed) is not given up on the way there; so is each walk on
  // to a later station.
  if (walk_allowance_s_ < 0) {
    walk_allowance_s_ = planning::walkDurationS(pose_, target_, params_.walk);
    walked_station_ = 0;
  } else if (station_ > walked_station_ || refinement_walk_) {
    walk_allowance_s_ += planning::walkDurationS(pose_, target_, params_.walk);
    walked_station_ = station_;
  }
  refinement_walk_ = false;
  recovered_for_target_ = false;
  frames_collected_ = 0;
  frames_without_candidate_ = 0;
  tracker_.forgetFeedback();
  walkTowardTarget();
}

void RobotContext::walkTowardTarget() {
  // Monitored by localisation: lost on the way, the robot first turns to a
  // landmark the colours learnt so far show, and the time that takes is
  // added to Time[Color], as a walk's is.
  hal::WalkCommand turn;
  if (params_.localize)
    perception::knownLandmarks(localiser_.table(), ledger_.known(), known_landmarks_);
  if (params_.localize && relocaliser_.update(estimate_, known_landmarks_, clock_.nowUs(), &turn)) {
    legs_.walk(turn);
    return;
  }
  if (walk_allowance_s_ >= 0) walk_allowance_s_ += relocaliser_.takeSpentS();
  // RequiredMotion: around the objects in the way, then turn to face the target.
  legs_.walk(planning::steer(pose_, target_, obstacles_, params_.walk));
}

bool RobotContext::atTargetPose() const {
  return planning::arrived(pose_, target_, params_.walk);
}

void RobotContext::startRotation() {
  rotating_ = true;
  legs_.walk(hal::WalkCommand{0.0, 0.0, params_.search_speed_radps});
}

void RobotContext::stopMotion() {
  rotating_ = false;
  legs_.stop();
}

bool RobotContext::poseUncertain() const {
  const auto& p = params_.recovery;
  if (!params_.localize || !p.enabled || recovered_for_target_ || recovery_failed_for_color_)
    return false;
  if (estimate_.spread_m <= p.trigger_spread_m) return false;
  // With two landmarks known, the walk turns to them instead (relocaliser_).
  if (known_landmarks_.size() >= 2) return false;
  return std::hypot(pose_.x_m - target_.x_m, pose_.y_m - target_.y_m) <= p.trigger_range_m;
}

void RobotContext::beginRelocalising() {
  recovered_for_target_ = true;
  recovery_.begin(clock_.nowUs());
}

void RobotContext::relocalise() {
  legs_.walk(recovery_.step(localiser_.labels(), camera_.pose(), estimate_, ledger_.known()));
  if (recovery_.fixed() && recovery_.fit().moves) {
    // The particles cover the fit's own uncertainty (along a corridor more
    // than across it), at least the floor's.
    const perception::RecoveryFit& fit = recovery_.fit();
    const auto& p = params_.recovery;
    localiser_.start(fit.pose, {std::max(fit.sigma.x_m, p.fixed_sigma_m),
                                std::max(fit.sigma.y_m, p.fixed_sigma_m),
                                std::max(fit.sigma.theta_rad, p.fixed_sigma_rad)});
    estimate_ = localiser_.estimate();
    pose_ = estimate_.pose;
  }
  if (recovery_.failed()) recovery_failed_for_color_ = true;
  // Time[Color] bounds the search, not the standing and looking.
  if ((recovery_.fixed() || recovery_.failed()) && walk_allowance_s_ >= 0)
    walk_allowance_s_ += recovery_.elapsedS(clock_.nowUs());
}

void RobotContext::collectSamples() {
  if (!body_still_) return;  // neither a sample nor a frame without the candidate
  if (!tracker_.found()) {
    ++frames_without_candidate_;
    return;
  }
  frames_without_candidate_ = 0;
  // The candidate's pixels, less those near the means of colours already known.
  // Not near the colour's own old model, which the light has moved.
  std::vector<vision::ColorModel> others;
  const bool stale = stale_[static_cast<size_t>(color_)];
  if (stale) {
    others = ledger_.models();
    others[static_cast<size_t>(color_)] = std::monostate{};
  }
  const auto kept = learning::selectCandidatePixels(
      tracker_.pixels(), ledger_.map(), stale ? others : ledger_.models(), params_.learner);
  observed_.insert(observed_.end(), kept.begin(), kept.end());
  ++frames_collected_;
}

bool RobotContext::stationSampled() const {
  return station_ + 1 < stations_.size() && frames_collected_ >= params_.frames_per_pose;
}

bool RobotContext::stationMissed() const {
  return station_ > 0 && rotationExceeded() && observed_.size() >= params_.min_samples;
}

bool RobotContext::enoughSamples() const {
  return frames_collected_ >= params_.frames_per_pose && observed_.size() >= params_.min_samples;
}

void RobotContext::runFitTest() {
  fit_ = learning::possibleGaussianFit(observed_, params_.learner, rng_);
}

void RobotContext::learnGaussian() {
  stale_[static_cast<size_t>(color_)] = false;  // a new model replaces the old
  learnt_from_[static_cast<size_t>(color_)] = observed_;
  ledger_.learnt(color_, learning::learnGaussParams(observed_), observed_,
                 learning::recordedPValue(fit_, params_.learner));
}

void RobotContext::learnHistogram() {
  if (refining_) {
    // Line 15: the validated histogram, updated with this object's samples.
    ledger_.refined(color_, observed_);
    std::vector<vision::Color3>& from = learnt_from_[static_cast<size_t>(color_)];
    from.insert(from.end(), observed_.begin(), observed_.end());
    return;
  }
  stale_[static_cast<size_t>(color_)] = false;  // a new model replaces the old
  learnt_from_[static_cast<size_t>(color_)] = observed_;
  ledger_.learnt(color_, learning::learnHistVals(observed_, params_.learner), observed_,
                 learning::recordedPValue(fit_, params_.learner));
}

void RobotContext::removeColorFromMap() {
  station_ = 0;  // the retry samples every station again
  ledger_.forget(color_);
}

std::vector<int> RobotContext::refinementTargets() const {
  if (color_ < 0) return {};
  std::vector<int> tried = refined_regions_;
  tried.push_back(region_);
  return perception::refinementCandidates(world_, static_cast<planning::ColorIndex>(color_), tried,
                                          pose_);
}

bool RobotContext::refinable() const {
  if (color_ < 0 || !tracker_.valid() ||
      !std::holds_alternative<vision::HistogramModel>(ledger_.model(color_))) {
    return false;
  }
  // Refining, the candidates before this one are in refined_regions_, the
  // first (learnt from, not refined from) among them.
  const size_t visited = refining_ ? refined_regions_.size() : 0;
  return visited < static_cast<size_t>(std::max(params_.max_refinements, 0)) &&
         !refinementTargets().empty();
}

void RobotContext::refine() {
  const std::vector<int> next = refinementTargets();
  if (!refining_) {
    // The colour is valid: known from now on, whatever the refinement does.
    ledger_.validate(color_, nowS());
    colorKnown(color_);
    refining_ = true;
  }
  refined_regions_.push_back(region_);
  ledger_.checkpoint(color_);
  if (next.empty()) return;  // refinable() said otherwise; nothing to target
  region_ = next.front();
  station_ = 0;
  refinement_walk_ = true;
}

void RobotContext::revertRefinement() {
  ledger_.rollback(color_);
}

void RobotContext::nextColor() {
  if (color_ >= 0 && refining_) {
    // Valid before it was refined: known, with the last model that passed.
    ledger_.closeRefined(color_);
    colorKnown(color_);
    refining_ = false;
    refined_regions_.clear();
  } else if (color_ >= 0) {
    // Only a validated colour counts as known. One whose time ran out between
    // learning and validation is taken out again rather than trusted.
    ledger_.close(color_, tracker_.valid(), nowS());
    if (ledger_.isKnown(color_)) colorKnown(color_);
  }
  if (color_ >= 0) stale_[static_cast<size_t>(color_)] = false;
  color_ = -1;
  region_ = -1;
}

bool RobotContext::requestRelearn(int color) {
  if (color < 0 || static_cast<size_t>(color) >= world_.colors.size() || color == color_)
    return false;
  ledger_.reopen(color);
  health_.forget(color);
  if (timed_color_ == color) timed_color_ = -1;  // Time[Color] starts afresh
  return true;
}

base::Status RobotContext::restore(std::span<const learning::RestoredColor> colors) {
  std::vector<bool> seen(world_.colors.size(), false);
  for (const learning::RestoredColor& r : colors) {
    if (r.color < 0 || static_cast<size_t>(r.color) >= world_.colors.size())
      return base::Error{"restored colour " + std::to_string(r.color) + " is not one of the " +
                         std::to_string(world_.colors.size()) + " colours of the world"};
    const std::string& name = world_.colors[static_cast<size_t>(r.color)];
    if (seen[static_cast<size_t>(r.color)])
      return base::Error{"restored colour '" + name + "' is given twice"};
    if (!vision::isLearnt(r.model))
      return base::Error{"restored colour '" + name + "' has no model"};
    seen[static_cast<size_t>(r.color)] = true;
  }
  for (const learning::RestoredColor& r : colors) {
    ledger_.restore(r);
    // The samples are gone with the earlier run: the monitor's reference is
    // drawn from the model instead.
    // (A generator of its own, so that Algorithm 2's draws stay as they were.)
    base::Random draws(static_cast<uint64_t>(r.color) + 1);
    learnt_from_[static_cast<size_t>(r.color)] = learning::drawFromModel(r.model, 1000, draws);
  }
  if (!colors.empty()) ledger_.publish();
  return base::Ok{};
}

void RobotContext::writeResults() {
  if (output_path_.empty()) return;
  if (const auto saved = vision::saveColorMap(ledger_.map(), output_path_); !saved)
    last_error_ = saved.error();
}

}  // namespace autochroma::color_learning
