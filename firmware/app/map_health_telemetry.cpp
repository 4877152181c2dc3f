#include "app/map_health_telemetry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace autochroma::app {
namespace {

using learning::ColorHealthState;

std::string nameOf(std::span<const std::string> names, int color) {
  if (color >= 0 && static_cast<size_t>(color) < names.size())
    return names[static_cast<size_t>(color)];
  return "colour " + std::to_string(color);
}

telemetry::MapHealth::State wireState(ColorHealthState state) {
  switch (state) {
    case ColorHealthState::kHealthy:
      return telemetry::MapHealth::HEALTHY;
    case ColorHealthState::kSuspect:
      return telemetry::MapHealth::SUSPECT;
    case ColorHealthState::kFailed:
      return telemetry::MapHealth::FAILED;
    case ColorHealthState::kUnknown:
      break;
  }
  return telemetry::MapHealth::UNKNOWN;
}

uint32_t clampedCount(auto n) {
  if (n < 0) return 0;
  return static_cast<uint32_t>(
      std::min<uint64_t>(static_cast<uint64_t>(n), std::numeric_limits<uint32_t>::max()));
}

std::string twoPlaces(double v) {
  if (std::isnan(v)) return "n/a";  // no window yet
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

std::string colours(size_t n) {
  return std::to_string(n) + (n == 1 ? " colour" : " colours");
}

}  // namespace

telemetry::MapHealth mapHealthMessage(const learning::MapHealthReport& report,
                                      std::span<const std::string> names, bool auto_relearn,
                                      int relearn_count) {
  telemetry::MapHealth m;
  for (size_t c = 0; c < report.colors.size(); ++c) {
    const learning::ColorHealth& h = report.colors[c];
    telemetry::MapHealth::Color* out = m.add_colors();
    out->set_name(nameOf(names, static_cast<int>(c)));
    out->set_state(wireState(h.state));
    out->set_share(static_cast<float>(h.share));
    out->set_baseline_share(static_cast<float>(h.baseline_share));
    out->set_divergence(static_cast<float>(h.divergence));
    out->set_p_value(static_cast<float>(h.p_value));
    out->set_luminance_ratio(static_cast<float>(h.luminance_ratio));
    out->set_window_pixels(clampedCount(h.window_pixels));
    out->set_bad_windows(clampedCount(h.bad_windows));
  }
  m.set_global_change(report.global_change);
  m.set_auto_relearn(auto_relearn);
  m.set_relearn_count(clampedCount(relearn_count));
  return m;
}

std::string relearningText(const color_learning::RobotContext::Relearning& r,
                           std::span<const std::string> names) {
  std::string what;
  if (r.global) {
    what = "relearning all " + colours(r.colors.size());
  } else {
    what = "relearning ";
    for (size_t i = 0; i < r.colors.size(); ++i)
      what += (i > 0 ? ", " : "") + nameOf(names, r.colors[i]);
  }
  if (r.by_operator) return "operator asked: " + what;
  if (r.retry) return "trying again what was not learnt: " + what;
  return (r.global ? "light changed everywhere: " : "light changed: ") + what;
}

void MapHealthWatch::reset(int relearn_count) {
  states_.clear();
  global_change_ = false;
  auto_relearn_.reset();
  relearn_count_ = relearn_count;
}

MapHealthWatch::Step MapHealthWatch::update(const learning::MapHealthReport& report,
                                            bool auto_relearn, int relearn_count,
                                            const color_learning::RobotContext::Relearning& last,
                                            std::span<const std::string> names) {
  Step step;
  if (relearn_count != relearn_count_) {
    relearn_count_ = relearn_count;
    step.relearning = relearningText(last, names);
    step.send_now = true;
  }
  if (auto_relearn_ != auto_relearn) {
    auto_relearn_ = auto_relearn;
    step.send_now = true;
  }
  states_.resize(report.colors.size(), ColorHealthState::kUnknown);
  size_t failing = 0;
  for (size_t c = 0; c < report.colors.size(); ++c) {
    const learning::ColorHealth& h = report.colors[c];
    if (h.state == ColorHealthState::kFailed) ++failing;
    if (h.state == states_[c]) continue;
    step.send_now = true;
    if (h.state == ColorHealthState::kFailed) {
      step.warnings.push_back("map health: " + nameOf(names, static_cast<int>(c)) +
                              " failing (share " + twoPlaces(h.share) + ", baseline " +
                              twoPlaces(h.baseline_share) + ")");
    }
    states_[c] = h.state;
  }
  if (report.global_change != global_change_) {
    global_change_ = report.global_change;
    step.send_now = true;
    if (global_change_) {
      step.warnings.push_back("map health: the light changed everywhere (" + colours(failing) +
                              " failing)");
    }
  }
  // Nothing to show before the monitor has colours (while learning).
  if (report.colors.empty()) step.send_now = false;
  return step;
}

}  // namespace autochroma::app
