#include "color_learning/robot_context.hpp"

#include <algorithm>
#include <cmath>

#include "color_learning/candidate_pixels.hpp"
#include "color_learning/occluders.hpp"
#include "color_learning/refinement.hpp"
#include "color_learning/valid_check.hpp"
#include "planning/floor_geometry.hpp"
#include "planning/occlusion.hpp"
#include "vision/color_map_file.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::color_learning {
namespace {

// The filter keeps its particles on the world's field, whatever the params
// say: with the lab's 6 x 4 m a corridor's far end drew the off-field penalty
// and kidnap samples came only from the lab's rectangle.
localization::ParticleFilterParams onField(localization::ParticleFilterParams p,
                                           const planning::FieldBounds& field) {
  p.bounds = field;
  return p;
}

std::vector<planning::CandidateRegion> floorPaintOf(const planning::WorldModel& world) {
  std::vector<planning::CandidateRegion> paint = world.markings;
  for (const planning::CandidateRegion& r : world.regions) {
    if (r.on_floor) paint.push_back(r);
  }
  return paint;
}

// The view with its centre moved by (dx, dy) pixels: where visual feedback
// found the object rather than where the pose puts it.
planning::ExpectedView movedBy(planning::ExpectedView view, double dx_px, double dy_px) {
  view.center_x_px += dx_px;
  view.center_y_px += dy_px;
  return view;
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
      map_(map),
      rng_(seed),
      pose_(start),
      models_(world.colors.size()),
      obstacles_(planning::obstaclesOf(world)),
      occluders_(planning::occludersOf(world)),
      floor_paint_(floorPaintOf(world)),
      detector_(perception::buildLandmarkTable(world), camera.intrinsics()),
      filter_(onField(params.filter, world.bounds)),
      relocaliser_(params.relocalise) {
  std::fill_n(pending_.begin(), std::min(world.colors.size(), pending_.size()), true);
  filter_.initialize(start, params_.start_sigma);
}

void RobotContext::onFrame(const hal::Frame& frame) {
  const hal::Odometry odo = legs_.readOdometry();
  if (rotating_) rotation_rad_ += std::abs(odo.dtheta_rad);

  frame_ = frame;
  vision::segmentAndExtract(frame_.view(), map_, labels_, regions_,
                            {params_.min_landmark_region_px, false});
  if (params_.localize) {
    // The landmarks the colours learnt so far show correct the odometry.
    filter_.predict(odo);
    detector_.detect(regions_, camera_.pose(), detections_);
    observations_.clear();
    perception::appendObservations(detections_, observations_);
    filter_.update(observations_, detector_.landmarks(), frame.timestamp_us);
    filter_.resample();
    estimate_ = filter_.estimate();
    pose_ = estimate_.pose;
  } else {
    pose_ = hal::compose(pose_, params_.filter.motion.calibrated(odo));
  }
  found_ = false;
  valid_ = false;
  box_ = {};
  predicted_ = {};
  if (color_ < 0 || region_ < 0) return;
  // Where the candidate object should be in this frame. Before its colour is
  // learnt it shows as unlabelled pixels there; once learnt (Valid()), as its
  // label. With an empty map the whole frame is one unlabelled region, so the
  // prediction, not connectivity, is what picks the candidate's pixels out.
  const planning::CandidateRegion& candidate = world_.regions[static_cast<size_t>(region_)];
  const hal::CameraIntrinsics camera = camera_.intrinsics();
  const planning::ExpectedView view =
      planning::expectedView(candidate, pose_, camera, camera_.pose());
  predicted_ = planning::innerBox(view, camera);
  // A known neighbour in view (the yellow band under a pink one) shows how
  // far the pose's error has moved the prediction.
  const ImageOffset anchor = neighbourShift(candidate, camera);
  box_ = planning::innerBox(view, camera, anchor.dx_px, anchor.dy_px);
  const int area = box_.area();
  if (area < params_.min_region_px) return;
  // Near enough that the object looks about as large as from the target pose;
  // a floor the robot stands on is as near as it gets, however far its
  // centre (a corridor's 11 m floor).
  const bool near_target =
      (candidate.on_floor && planning::onFloorRegion(candidate, pose_)) ||
      view.distance_m <= params_.search_distance_factor *
                                 planning::viewingDistance(candidate, camera, params_.view) +
                             params_.search_distance_margin_m;
  const bool at_station = atStation(candidate);
  const double full_area = view.width_px * view.height_px;
  // Mostly in view, along each axis; or filling half the image along it: a
  // corridor's wall from 2 m is taller than the image and, above the
  // horizon, out of its top.
  if (!candidate.on_floor) {
    const auto in_view = [f = params_.min_in_view_fraction](int seen, double full, int image) {
      return seen >= f * std::min<double>(full, image) || 2 * seen >= image;
    };
    // A face's box is the part of it that shows whole from foot to top.
    const double full_height = view.has_inner ? view.inner_full_height_px : view.height_px;
    if (!in_view(box_.x1 - box_.x0, view.sampleWidthPx(), camera.width_px) ||
        !in_view(box_.y1 - box_.y0, full_height, camera.height_px)) {
      return;
    }
  }
  // Valid() looks where visual feedback last found the object, not where the
  // pose alone puts it: a few degrees of heading error move a band 0.7 m
  // away by more than its own width, and the model learnt there is right.
  const auto label = static_cast<vision::Label>(color_);
  valid_ = showsOnlyAt(
               labels_, regions_, label,
               planning::innerBox(view, camera, feedback_dx_px_, feedback_dy_px_),
               planning::clippedBox(movedBy(view, feedback_dx_px_, feedback_dy_px_), camera, 2.0),
               view, candidate.on_floor, params_.region_check.size_tolerance, params_.valid) &&
           !paintsTheRoom(labels_, world_, color_, pose_, camera, camera_.pose(), params_.valid,
                          room_top_);
  if (!near_target || !at_station) return;
  // Visual feedback: the most uniform mostly-unlabelled placement of the box
  // near the prediction (candidate_search.hpp).
  search_labels_ = labels_;
  hideObjectsBefore(world_, candidate, view, pose_, camera, camera_.pose(),
                    params_.occluder_margin_m, params_.occluder_grow, search_labels_);
  search_.prepare(frame_.view(), search_labels_);
  CandidateSearchParams search = params_.search;
  search.min_unlabeled_fraction = params_.min_unlabeled_fraction;
  search.open_ends = candidate.face;
  if (refining_) {
    search.use_reference = true;
    search.reference = learnt_mean_[static_cast<size_t>(color_)];
    search.reference_distance = params_.refine_max_chroma_distance;
  }
  CandidateMatch match;
  if (candidate.on_floor) {
    // The floor does not move when the legs slip, and sliding toward the most
    // uniform placement would climb from a patterned carpet onto the plainer
    // wall: the prediction is sampled as it is, if still mostly unlabelled.
    match = search_.inPlace(box_, params_.min_unlabeled_fraction);
  } else {
    match = search_.refine(box_, search);
  }
  // A carpet's pattern is its colour, not a sign of straddling two things;
  // nor is the spread of a wall that fills the view under uneven light.
  const bool fills_view =
      full_area >= params_.search.fills_view_fraction * camera.width_px * camera.height_px;
  if (!match.found ||
      (!candidate.on_floor && !fills_view && match.sigma > params_.max_region_sigma)) {
    return;
  }
  const auto center = [](int a, int b) { return 0.5 * (a + b); };
  const double dx = center(match.box.x0, match.box.x1) - center(predicted_.x0, predicted_.x1);
  const double dy = center(match.box.y0, match.box.y1) - center(predicted_.y0, predicted_.y1);
  // An object's box is shrunk to keep its edges (and what is behind them) out.
  // A floor's pixels are picked by geometry with a margin instead, and its
  // box is the whole of its image: shrunk, it left out the corners the lens
  // darkens, and a Gaussian of the middle missed 8 % of the lab's carpet. A
  // face's box lies inside it from end to end: only its foot and top, where
  // the pose's error shows, are kept out (across, a fifth of the lab's blue
  // goal and white border were missed).
  const double kept_down = candidate.on_floor ? 1.0 : params_.sample_shrink;
  const double kept_across = candidate.on_floor || candidate.face ? 1.0 : params_.sample_shrink;
  const int shrink_x = static_cast<int>((1.0 - kept_across) / 2 * (match.box.x1 - match.box.x0));
  const int shrink_y = static_cast<int>((1.0 - kept_down) / 2 * (match.box.y1 - match.box.y0));
  box_ = {match.box.x0 + shrink_x, match.box.y0 + shrink_y, match.box.x1 - shrink_x,
          match.box.y1 - shrink_y};
  if (box_.area() < params_.min_region_px) return;
  // A region that needs another colour is told apart by it: that colour must
  // show around the box where it was found (a pink band next to the yellow one).
  // Refining a known colour, its chroma told the region apart instead.
  const planning::ImageBox around = planning::clippedBox(movedBy(view, dx, dy), camera, 3.0);
  const std::span<const planning::ColorIndex> needs =
      refining_ ? std::span<const planning::ColorIndex>{} : candidate.needs;
  for (planning::ColorIndex need : needs) {
    if (countInBox(labels_, around, static_cast<vision::Label>(need)) < params_.min_neighbour_px)
      return;
  }
  const SampledFrame seen{frame_, labels_, search_labels_, pose_, camera, camera_.pose()};
  gatherCandidatePixels(
      candidate, box_, seen,
      {world_, floor_paint_, occluders_, params_.floor_margin_m, params_.wall_sample_exclusion},
      candidate_pixels_);
  // A sliver of floor at the image's corner, glimpsed while turning, would
  // hold the robot in Collecting without ever filling Observed.
  if (candidate.on_floor && candidate_pixels_.size() < params_.min_floor_px) return;
  found_ = true;
  feedback_dx_px_ = dx;
  feedback_dy_px_ = dy;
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

ImageOffset RobotContext::neighbourShift(const planning::CandidateRegion& candidate,
                                         const hal::CameraIntrinsics& camera) const {
  if (candidate.on_floor) return {};
  for (const planning::CandidateRegion& n : world_.regions) {
    if (&n == &candidate || !known_[static_cast<size_t>(n.color)] ||
        std::find(candidate.needs.begin(), candidate.needs.end(), n.color) ==
            candidate.needs.end() ||
        !planning::stackedTogether(candidate, n)) {
      continue;
    }
    const planning::ExpectedView seen = planning::expectedView(n, pose_, camera, camera_.pose());
    if (const auto shift = neighbourOffset(regions_, static_cast<vision::Label>(n.color), seen,
                                           camera, params_.anchor)) {
      return *shift;
    }
  }
  return {};
}

void RobotContext::chooseNextColor() {
  const auto choice = planner_.bestColorToLearn(pose_, known(), pending());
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
    refinement_unvalidated_ = false;
    refined_regions_.clear();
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
    const int best = refining_ ? -1 : planner_.bestRegion(color_, pose_, known());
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
  frames_collected_ = 0;
  frames_without_candidate_ = 0;
  feedback_dx_px_ = feedback_dy_px_ = 0.0;
  walkTowardTarget();
}

void RobotContext::walkTowardTarget() {
  // Monitored by localisation: lost on the way, the robot first turns to a
  // landmark the colours learnt so far show, and the time that takes is
  // added to Time[Color], as a walk's is.
  hal::WalkCommand turn;
  if (params_.localize) knownLandmarks(detector_.table(), known(), known_landmarks_);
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

void RobotContext::collectSamples() {
  if (!found_) {
    ++frames_without_candidate_;
    return;
  }
  frames_without_candidate_ = 0;
  // The candidate's pixels (onFrame), less those near the means of colours
  // already known.
  const auto kept =
      learning::selectCandidatePixels(candidate_pixels_, map_, models_, params_.learner);
  observed_.insert(observed_.end(), kept.begin(), kept.end());
  ++frames_collected_;
}

bool RobotContext::stationSampled() const {
  return station_ + 1 < stations_.size() && frames_collected_ >= params_.frames_per_pose;
}

void RobotContext::nextStation() {
  ++station_;
}

bool RobotContext::stationMissed() const {
  return station_ > 0 && rotationExceeded() && observed_.size() >= params_.min_samples;
}

bool RobotContext::enoughSamples() const {
  return frames_collected_ >= params_.frames_per_pose && observed_.size() >= params_.min_samples;
}

void RobotContext::runFitTest() {
  switch (params_.learner.policy) {
    case learning::ModelPolicy::kGaussHist:
      fit_ = learning::GoodnessOfFit(params_.learner.fit).test(observed_, rng_);
      break;
    // The baselines without the test answer through a p-value that forces
    // their choice.
    case learning::ModelPolicy::kAllGauss:
      fit_ = {};
      fit_.p_value = 1.0;
      break;
    case learning::ModelPolicy::kAllHist:
      fit_ = {};
      fit_.p_value = 0.0;
      break;
  }
}

void RobotContext::learnGaussian() {
  vision::GaussianModel g;
  g.add(observed_);
  models_[static_cast<size_t>(color_)] = g;
  noteLearnt();
}

void RobotContext::learnHistogram() {
  const auto c = static_cast<size_t>(color_);
  if (refining_) {
    // Line 15: the validated histogram, updated with this object's samples.
    if (const auto* valid = std::get_if<vision::HistogramModel>(&validated_model_)) {
      vision::HistogramModel h = *valid;
      h.add(observed_);
      models_[c] = std::move(h);
      refinement_unvalidated_ = true;
      records_[c].samples += observed_.size();
      ++records_[c].refinements;
    }
    return;
  }
  vision::HistogramModel h(params_.learner.histogram_bins, params_.learner.smoothing);
  h.add(observed_);
  models_[c] = std::move(h);
  noteLearnt();
}

void RobotContext::noteLearnt() {
  vision::GaussianModel moments;
  moments.add(observed_);
  learnt_mean_[static_cast<size_t>(color_)] = moments.mean();
  ColorRecord& r = records_[static_cast<size_t>(color_)];
  // The baselines without a test report no p-value.
  r.p_value = params_.learner.policy == learning::ModelPolicy::kGaussHist ? fit_.p_value : -1.0;
  r.samples = observed_.size();
  ++r.attempts;
}

void RobotContext::updateColorMap() {
  map_.update(models_, params_.map);
}

void RobotContext::removeColorFromMap() {
  station_ = 0;  // the retry samples every station again
  models_[static_cast<size_t>(color_)] = std::monostate{};
  map_.remove(static_cast<vision::Label>(color_));
}

std::vector<int> RobotContext::refinementTargets() const {
  if (color_ < 0) return {};
  std::vector<int> tried = refined_regions_;
  tried.push_back(region_);
  return refinementCandidates(world_, static_cast<planning::ColorIndex>(color_), tried, pose_);
}

bool RobotContext::refinable() const {
  if (!valid_ || color_ < 0 ||
      !std::holds_alternative<vision::HistogramModel>(models_[static_cast<size_t>(color_)])) {
    return false;
  }
  // Refining, the candidates before this one are in refined_regions_, the
  // first (learnt from, not refined from) among them.
  const size_t visited = refining_ ? refined_regions_.size() : 0;
  return visited < static_cast<size_t>(std::max(params_.max_refinements, 0)) &&
         !refinementTargets().empty();
}

void RobotContext::refine() {
  const auto c = static_cast<size_t>(color_);
  const std::vector<int> next = refinementTargets();
  if (!refining_) {
    // The colour is valid: known from now on, whatever the refinement does.
    known_[c] = true;
    records_[c].learnt_at_s = static_cast<double>(clock_.nowUs()) * 1e-6;
    refining_ = true;
  }
  refined_regions_.push_back(region_);
  validated_model_ = models_[c];
  validated_record_ = records_[c];
  refinement_unvalidated_ = false;
  if (next.empty()) return;  // refinable() said otherwise; nothing to target
  region_ = next.front();
  station_ = 0;
  refinement_walk_ = true;
}

void RobotContext::revertRefinement() {
  const auto c = static_cast<size_t>(color_);
  if (refinement_unvalidated_) {
    models_[c] = validated_model_;
    records_[c] = validated_record_;
    map_.update(models_, params_.map);
    refinement_unvalidated_ = false;
  }
}

void RobotContext::nextColor() {
  if (color_ >= 0 && refining_) {
    // Valid before it was refined: known, with the last model that passed.
    revertRefinement();
    pending_[static_cast<size_t>(color_)] = false;
    refining_ = false;
    refined_regions_.clear();
  } else if (color_ >= 0) {
    const auto c = static_cast<size_t>(color_);
    pending_[c] = false;
    // Only a validated colour counts as known. One whose time ran out between
    // learning and validation is taken out again rather than trusted.
    known_[c] = valid_ && vision::isLearnt(models_[c]);
    if (known_[c]) records_[c].learnt_at_s = static_cast<double>(clock_.nowUs()) * 1e-6;
    if (!known_[c] && vision::isLearnt(models_[c])) {
      models_[c] = std::monostate{};
      map_.remove(static_cast<vision::Label>(color_));
    }
  }
  color_ = -1;
  region_ = -1;
}

bool RobotContext::requestRelearn(int color) {
  if (color < 0 || static_cast<size_t>(color) >= world_.colors.size() || color == color_)
    return false;
  const auto c = static_cast<size_t>(color);
  models_[c] = std::monostate{};
  map_.remove(static_cast<vision::Label>(color));
  known_[c] = false;
  pending_[c] = true;
  records_[c].learnt_at_s = -1.0;
  if (timed_color_ == color) timed_color_ = -1;  // Time[Color] starts afresh
  return true;
}

void RobotContext::writeResults() {
  if (output_path_.empty()) return;
  if (const auto saved = vision::saveColorMap(map_, output_path_); !saved)
    last_error_ = saved.error();
}

}  // namespace autochroma::color_learning
