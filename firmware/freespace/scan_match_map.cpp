#include "freespace/scan_match_map.hpp"

#include <cmath>

namespace autochroma::freespace {

LocalScanMap::LocalScanMap(const LocalScanMapParams& params) : params_(params) {}

void LocalScanMap::clear() {
  keys_.clear();
  field_ = LikelihoodField{};
  counts_ = {};
  stale_ = 0;
  refusals_ = 0;
}

void LocalScanMap::rebuild() {
  merged_.clear();
  for (const KeyScan& k : keys_)
    merged_.insert(merged_.end(), k.world.begin(), k.world.end());
  field_.build(merged_, params_.field);
  stale_ = 0;
  ++rebuilds_;
}

ScanMatch LocalScanMap::correct(const hal::RangeScan& scan, const hal::Pose2D& predicted,
                                double travelled_m) {
  if (!scan.valid) {
    ++counts_.refused;
    ScanMatch m;
    m.reason = "the scan is not valid";
    m.pose = m.best = predicted;
    return m;
  }
  const std::vector<ScanPoint> points = scanPoints(scan);
  ScanMatch m = matchScan(field_, points, predicted, params_.match);
  switch (m.status) {
    case MatchStatus::kMatched:
      ++counts_.matched;
      break;
    case MatchStatus::kPartial:
      ++counts_.partial;
      break;
    case MatchStatus::kRefused:
      ++counts_.refused;
      break;
  }

  // A refused scan joins the map only when there is none to match against:
  // one that fits nowhere would put its walls wherever the prediction had
  // drifted to. So many refusals in a row mean the robot is somewhere the map
  // no longer describes (a long laser fault, a push): the map is let go, and
  // a new one starts from here.
  refusals_ = m.corrected() ? 0 : refusals_ + 1;
  if (refusals_ >= params_.reset_after_refusals && !keys_.empty()) {
    keys_.clear();
    field_ = LikelihoodField{};
    stale_ = 0;
    ++resets_;
  }
  // A key scan when the robot has moved or turned enough since the last one
  // (or there is none): the map then holds the place, not the time spent in it.
  bool rebuild_due = false;
  const bool may_join = m.corrected() || keys_.empty();
  const bool due = keys_.empty() ||
                   std::hypot(m.pose.x_m - keys_.back().pose.x_m,
                              m.pose.y_m - keys_.back().pose.y_m) >= params_.key_distance_m ||
                   std::abs(hal::wrapAngle(m.pose.theta_rad - keys_.back().pose.theta_rad)) >=
                       params_.key_angle_rad;
  if (may_join && due && points.size() >= static_cast<size_t>(params_.match.min_points)) {
    KeyScan key;
    key.pose = m.pose;
    key.travelled_m = travelled_m;
    const double c = std::cos(m.pose.theta_rad);
    const double s = std::sin(m.pose.theta_rad);
    key.world.reserve(points.size());
    size_t outside = 0;
    for (const ScanPoint& p : points) {
      key.world.push_back({static_cast<float>(m.pose.x_m + c * p.x_m - s * p.y_m),
                           static_cast<float>(m.pose.y_m + s * p.x_m + c * p.y_m)});
      if (!field_.contains(key.world.back().x_m, key.world.back().y_m)) ++outside;
    }
    // Stamped into the field as it is, unless too much of it lies outside.
    if (field_.empty() ||
        static_cast<double>(outside) > params_.outside_share * static_cast<double>(points.size()))
      rebuild_due = true;
    else
      field_.add(key.world);
    keys_.push_back(std::move(key));
  }
  while (!keys_.empty() && (keys_.size() > params_.max_key_scans ||
                            travelled_m - keys_.front().travelled_m > params_.window_m)) {
    keys_.pop_front();
    ++stale_;
  }
  if (rebuild_due || stale_ > params_.stale_key_scans) rebuild();
  return m;
}

}  // namespace autochroma::freespace
