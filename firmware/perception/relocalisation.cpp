#include "perception/relocalisation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hal/pose.hpp"

namespace autochroma::perception {

void knownLandmarks(const perception::LandmarkTable& table, std::span<const bool> known,
                    std::vector<localization::Landmark>& out) {
  const auto is_known = [&](planning::ColorIndex c) {
    return c >= 0 && static_cast<size_t>(c) < known.size() && known[static_cast<size_t>(c)];
  };
  out.clear();
  for (const perception::BeaconSpec& b : table.beacons) {
    if (is_known(b.top_color) && is_known(b.bottom_color))
      out.push_back(table.landmarks[static_cast<size_t>(b.landmark)]);
  }
  for (const perception::GoalSpec& g : table.goals) {
    if (is_known(g.color)) out.push_back(table.landmarks[static_cast<size_t>(g.landmark)]);
  }
}

bool Relocaliser::update(const localization::PoseEstimate& estimate,
                         std::span<const localization::Landmark> landmarks, int64_t now_us,
                         hal::WalkCommand* turn) {
  const hal::Pose2D& pose = estimate.pose;
  const auto bearing = [&pose](const localization::Landmark& l) {
    return std::atan2(l.y_m - pose.y_m, l.x_m - pose.x_m);
  };
  if (active_) {
    const double turned_s = static_cast<double>(now_us - started_us_) * 1e-6;
    const bool looked = facing_since_us_ >= 0 &&
                        static_cast<double>(now_us - facing_since_us_) * 1e-6 >= params_.look_s;
    if (looked) {
      ++target_;
      facing_since_us_ = -1;
    }
    if (estimate.spread_m < params_.found_spread_m || turned_s >= params_.max_turn_s ||
        target_ >= targets_.size()) {
      active_ = false;
      spent_s_ += turned_s;
      cooldown_until_us_ = now_us + static_cast<int64_t>(params_.cooldown_s * 1e6);
      return false;
    }
  } else {
    if (now_us < cooldown_until_us_ || estimate.spread_m <= params_.lost_spread_m) return false;
    // The nearest landmark in reach, then the nearest well apart from it.
    std::vector<std::pair<double, localization::Landmark>> reach;
    for (const localization::Landmark& l : landmarks) {
      const double d = std::hypot(l.x_m - pose.x_m, l.y_m - pose.y_m);
      if (d >= params_.min_distance_m && d <= params_.max_distance_m) reach.push_back({d, l});
    }
    if (reach.empty()) return false;
    std::stable_sort(reach.begin(), reach.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    targets_ = {reach.front().second};
    for (size_t i = 1; i < reach.size(); ++i) {
      if (std::abs(hal::wrapAngle(bearing(reach[i].second) - bearing(targets_[0]))) >=
          params_.min_separation_rad) {
        targets_.push_back(reach[i].second);
        break;
      }
    }
    // One landmark cannot fix the pose: with only the yellow goal known, the
    // walk to the blue one turned back to it every few steps.
    if (targets_.size() < 2) return false;
    active_ = true;
    target_ = 0;
    facing_since_us_ = -1;
    started_us_ = now_us;
  }
  const double error = hal::wrapAngle(bearing(targets_[target_]) - pose.theta_rad);
  *turn = {};
  if (std::abs(error) > params_.facing_tolerance_rad) {
    turn->omega_radps =
        std::clamp(params_.turn_gain * error, -params_.max_turn_radps, params_.max_turn_radps);
  } else if (facing_since_us_ < 0) {
    facing_since_us_ = now_us;
  }
  return true;
}

double Relocaliser::takeSpentS() {
  const double s = spent_s_;
  spent_s_ = 0.0;
  return s;
}

}  // namespace autochroma::perception
