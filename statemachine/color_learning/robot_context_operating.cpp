// RobotContext after learning (issue 27): the map-health monitor's evidence
// each frame, the patrol of Operating, and relearning what a change of light
// broke (docs/map_health.md). Apart from robot_context.cpp, which is
// Algorithm 1's bookkeeping, because this is the work after it.
#include <algorithm>
#include <utility>

#include "color_learning/robot_context.hpp"
#include "planning/navigation.hpp"

namespace autochroma::color_learning {
namespace {

// The map-health monitor's coverage: the share of the frame's lower half (the
// robot's own field, whatever its pose) labelled with some colour, on every
// other pixel of every other row.
double labelledShare(const vision::LabelImage& labels, size_t colors) {
  int64_t labelled = 0;
  int64_t total = 0;
  for (int y = labels.height() / 2; y < labels.height(); y += 2) {
    for (int x = 0; x < labels.width(); x += 2) {
      ++total;
      labelled += labels.at(x, y) < colors ? 1 : 0;
    }
  }
  return total > 0 ? static_cast<double>(labelled) / static_cast<double>(total) : 0.0;
}

}  // namespace

void RobotContext::watchMapHealth() {
  if (!monitoring_) return;
  // Coverage while patrolling only: while (re)learning the robot looks at
  // its targets, and a baseline measured facing the colour just learnt
  // would make the patrol's ordinary views look like a change.
  if (patrolling_) {
    health_.observeCoverage(labelledShare(localiser_.labels(), world_.colors.size()),
                            frame_.timestamp_us);
  }
  if (++frames_since_evidence_ < std::max(params_.operating.evidence_every_frames, 1)) return;
  frames_since_evidence_ = 0;
  const double spread_m = params_.localize ? estimate_.spread_m : -1.0;
  health_.observeLocalisation(spread_m, frame_.timestamp_us);
  perception::expectedPixels(world_, pose_, spread_m, camera_.intrinsics(), camera_.pose(),
                             frame_.view(), params_.operating.evidence, evidence_);
  for (const perception::ColorEvidence& e : evidence_) {
    // The colour being learnt again has no model to check yet.
    if (e.color != color_ && ledger_.isKnown(e.color))
      health_.observe(e.color, e.pixels, ledger_.map(), frame_.timestamp_us);
  }
  health_report_ = health_.report(frame_.timestamp_us);
}

void RobotContext::colorKnown(int color) {
  if (monitoring_) health_.reset(color, learnt_from_[static_cast<size_t>(color)]);
}

int RobotContext::requestRelearnChanged() {
  std::vector<int> colors = health_.failedColors();
  const bool global = health_.globalChange() || colors.empty();
  return relearn(global ? std::vector<int>{} : std::move(colors), global, true);
}

int RobotContext::relearn(std::vector<int> colors, bool global, bool by_operator, bool retry) {
  if (global) {
    colors.clear();
    for (size_t c = 0; c < world_.colors.size(); ++c) {
      if (ledger_.isKnown(static_cast<int>(c))) colors.push_back(static_cast<int>(c));
    }
  }
  Relearning r{nowS(), {}, global, by_operator, retry};
  // A colour failed: the light changed, and the colours the monitor has
  // had no evidence of since they were learnt (small or seldom in view)
  // cannot be vouched for; they are relearnt too, keeping their old models
  // meanwhile, as for a global change.
  std::vector<bool> keep_model(world_.colors.size(), global);
  if (!global && !by_operator && !retry) {
    for (size_t c = 0; c < world_.colors.size(); ++c) {
      const int i = static_cast<int>(c);
      if (ledger_.isKnown(i) && health_.health(i).state == learning::ColorHealthState::kUnknown &&
          std::find(colors.begin(), colors.end(), i) == colors.end()) {
        colors.push_back(i);
        keep_model[c] = true;
      }
    }
  }
  for (int c : colors) {
    if (keep_model[static_cast<size_t>(c)] && c != color_ && ledger_.isKnown(c)) {
      // The old models stay in the map, so that localisation keeps what
      // they still label, until each is replaced (ColorLedger::requeue).
      ledger_.requeue(c);
      stale_[static_cast<size_t>(c)] = true;
      health_.forget(c);
      if (timed_color_ == c) timed_color_ = -1;
      r.colors.push_back(c);
    } else if (requestRelearn(c)) {
      r.colors.push_back(c);
    }
  }
  if (r.colors.empty()) return 0;
  ++relearn_count_;
  const int queued = static_cast<int>(r.colors.size());
  last_relearning_ = std::move(r);
  health_report_ = health_.report(clock_.nowUs());
  return queued;
}

bool RobotContext::mapNeedsRelearn() const {
  return auto_relearn_ && monitoring_ &&
         (!health_.failedColors().empty() || health_.globalChange());
}

void RobotContext::beginRelearn() {
  relearn(health_.failedColors(), health_.globalChange(), false);
}

bool RobotContext::relearnPending() const {
  const std::span<const bool> pending = ledger_.pending();
  return std::any_of(pending.begin(), pending.end(), [](bool p) { return p; });
}

bool RobotContext::retryDue() const {
  if (!auto_relearn_ || retry_at_s_ < 0 || nowS() < retry_at_s_) return false;
  for (size_t c = 0; c < world_.colors.size(); ++c) {
    if (!ledger_.isKnown(static_cast<int>(c))) return true;
  }
  return false;
}

void RobotContext::retryUnlearnt() {
  std::vector<int> colors;
  for (size_t c = 0; c < world_.colors.size(); ++c) {
    if (!ledger_.isKnown(static_cast<int>(c))) colors.push_back(static_cast<int>(c));
  }
  relearn(std::move(colors), false, false, true);
  retry_wait_s_ *= 2.0;
  retry_at_s_ = -1.0;  // set again when the robot is back at work
}

void RobotContext::beginOperating() {
  writeResults();  // line 29, as Done does
  bool all_known = true;
  for (size_t c = 0; c < world_.colors.size(); ++c)
    all_known = all_known && ledger_.isKnown(static_cast<int>(c));
  // The first wait, and again whenever every colour is known.
  if (retry_wait_s_ <= 0 || all_known) retry_wait_s_ = params_.operating.retry_after_s;
  retry_at_s_ = all_known ? -1.0 : nowS() + retry_wait_s_;
  if (monitoring_) return;  // resumed after a pause or a fault, or back from relearning
  monitoring_ = true;
  for (size_t c = 0; c < world_.colors.size(); ++c) {
    if (ledger_.isKnown(static_cast<int>(c))) colorKnown(static_cast<int>(c));
  }
}

void RobotContext::planPatrol() {
  patrolling_ = true;
  if (world_.patrol.empty()) {
    target_ = pose_;  // nowhere to go: it stands and watches
  } else {
    target_ = world_.patrol[patrol_point_ % world_.patrol.size()];
  }
  patrol_leg_start_us_ = clock_.nowUs();
  // A point the walk cannot reach (a robot stands on it) is given up after
  // twice the walk's time, and the patrol goes on.
  patrol_leg_allowance_s_ = 2.0 * planning::walkDurationS(pose_, target_, params_.walk) + 10.0;
  walkTowardTarget();
}

bool RobotContext::atPatrolPoint() const {
  if (world_.patrol.empty()) return false;
  return atTargetPose() || static_cast<double>(clock_.nowUs() - patrol_leg_start_us_) * 1e-6 >=
                               patrol_leg_allowance_s_;
}

void RobotContext::nextPatrolPoint() {
  ++patrol_point_;
  planPatrol();
}

}  // namespace autochroma::color_learning
