#include "learning/map_health.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::learning {
namespace {

// The q-quantile of `values` (linear between order statistics); sorts them.
double quantileOf(std::vector<double>& values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(at));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

bool validColor(int color, size_t count) {
  return color >= 0 && static_cast<size_t>(color) < count;
}

}  // namespace

const char* healthStateName(ColorHealthState state) {
  switch (state) {
    case ColorHealthState::kUnknown:
      return "unknown";
    case ColorHealthState::kHealthy:
      return "healthy";
    case ColorHealthState::kSuspect:
      return "suspect";
    case ColorHealthState::kFailed:
      return "failed";
  }
  return "unknown";
}

MapHealthMonitor::MapHealthMonitor(size_t color_count, MapHealthParams params, uint64_t seed)
    : params_(params), rng_(seed), health_(color_count), tracks_(color_count) {}

void MapHealthMonitor::clearWindow(Track& track) {
  track.window.clear();
  track.window_pixels = 0;
  track.window_sum_y = 0.0;
  track.frame_shares.clear();
}

void MapHealthMonitor::reset(int color, std::span<const vision::Color3> reference) {
  if (!validColor(color, tracks_.size())) return;
  Track& t = tracks_[static_cast<size_t>(color)];
  t.learnt = true;
  resetCoverage();  // the map changed
  // Evenly spaced: the samples come frame by frame, so this keeps every frame's.
  const size_t keep =
      std::min(reference.size(), std::max<size_t>(params_.max_reference_samples, 1));
  t.reference.clear();
  for (size_t k = 0; k < keep; ++k)
    t.reference.push_back(reference[k * reference.size() / keep]);
  t.reference_values = {};
  double sum_y = 0.0;
  for (const vision::Color3& c : t.reference) {
    for (size_t i = 0; i < 3; ++i)
      ++t.reference_values[i][c.c[i]];
    sum_y += c.c[0];
  }
  t.reference_mean_y = t.reference.empty() ? 0.0 : sum_y / static_cast<double>(t.reference.size());
  clearWindow(t);
  t.baseline_shares.clear();
  t.good_windows = 0;
  t.diverged_windows = 0;
  health_[static_cast<size_t>(color)] = ColorHealth{};
}

void MapHealthMonitor::forget(int color) {
  if (!validColor(color, tracks_.size())) return;
  Track& t = tracks_[static_cast<size_t>(color)];
  t = Track{};
  health_[static_cast<size_t>(color)] = ColorHealth{};
  // The map changed: what it covers is measured afresh.
  resetCoverage();
  if (std::none_of(tracks_.begin(), tracks_.end(), [](const Track& k) { return k.learnt; })) {
    lost_armed_ = false;
    lost_since_us_ = -1;
    lost_ = false;
  }
}

void MapHealthMonitor::resetCoverage() {
  coverage_frames_.clear();
  coverage_baselines_.clear();
  coverage_window_start_us_ = -1;
  coverage_ = -1.0;
  coverage_baseline_ = -1.0;
  coverage_bad_ = 0;
  coverage_lost_ = false;
}

void MapHealthMonitor::observeCoverage(double labelled_share, int64_t time_us) {
  if (!std::isfinite(labelled_share) ||
      std::none_of(tracks_.begin(), tracks_.end(), [](const Track& k) { return k.learnt; }))
    return;
  if (coverage_window_start_us_ < 0) coverage_window_start_us_ = time_us;
  coverage_frames_.push_back(std::clamp(labelled_share, 0.0, 1.0));
  if (static_cast<double>(time_us - coverage_window_start_us_) * 1e-6 < params_.coverage_window_s)
    return;
  coverage_ = quantileOf(coverage_frames_, params_.coverage_quantile);
  coverage_frames_.clear();
  coverage_window_start_us_ = -1;
  if (coverage_baseline_ < 0) {
    coverage_baselines_.push_back(coverage_);
    if (static_cast<int>(coverage_baselines_.size()) >= params_.coverage_baseline_windows)
      coverage_baseline_ = quantileOf(coverage_baselines_, 0.5);
    return;
  }
  coverage_bad_ = coverage_ < coverage_baseline_ - params_.coverage_drop ? coverage_bad_ + 1 : 0;
  coverage_lost_ = coverage_bad_ >= params_.coverage_bad_windows;
}

void MapHealthMonitor::observeLocalisation(double spread_m, int64_t time_us) {
  if (spread_m < 0 ||
      std::none_of(tracks_.begin(), tracks_.end(), [](const Track& k) { return k.learnt; }))
    return;
  if (spread_m <= params_.lost_spread_m) {
    lost_armed_ = true;
    lost_since_us_ = -1;
    lost_ = false;
    return;
  }
  if (!lost_armed_) return;
  if (lost_since_us_ < 0) lost_since_us_ = time_us;
  lost_ = static_cast<double>(time_us - lost_since_us_) * 1e-6 >= params_.lost_after_s;
}

void MapHealthMonitor::observe(int color, std::span<const vision::Color3> pixels,
                               const vision::ColorMap& map, int64_t time_us) {
  if (!validColor(color, tracks_.size())) return;
  Track& t = tracks_[static_cast<size_t>(color)];
  if (!t.learnt || pixels.empty() || pixels.size() < params_.min_frame_pixels) return;
  const auto label = static_cast<vision::Label>(color);
  const size_t keep = params_.max_window_samples;
  size_t labelled = 0;
  for (const vision::Color3& p : pixels) {
    if (map.lookup(p) == label) ++labelled;
    t.window_sum_y += p.c[0];
    // Reservoir sampling (Algorithm R): every pixel of the window is kept
    // with the same chance, however the frames' sizes differ.
    if (t.window.size() < keep) {
      t.window.push_back(p);
    } else if (keep > 0) {
      const uint32_t j = rng_.below(static_cast<uint32_t>(t.window_pixels + 1));
      if (j < keep) t.window[j] = p;
    }
    ++t.window_pixels;
  }
  t.frame_shares.push_back(static_cast<double>(labelled) / static_cast<double>(pixels.size()));
  if (static_cast<int>(t.frame_shares.size()) >= params_.window_frames &&
      t.window_pixels >= params_.min_window_pixels) {
    closeWindow(t, health_[static_cast<size_t>(color)], time_us);
  }
}

void MapHealthMonitor::measureDivergence(const Track& t, ColorHealth& h) {
  h.divergence = 0.0;
  h.p_value = 1.0;
  if (t.reference.empty() || t.window.empty()) return;
  const int bins = binsPerChannelFor(std::min(t.window.size(), t.reference.size()),
                                     params_.divergence_samples_per_cell, 2, kMaxBinsPerChannel);
  CellBinning binning;
  binning.bins = bins;
  for (size_t i = 0; i < 3; ++i)
    binning.channel[i] = sampleQuantileBins(t.reference_values[i], bins);
  cells_scratch_.clear();
  for (const vision::Color3& c : t.window)
    cells_scratch_.push_back(binning.cellOf(c));
  for (const vision::Color3& c : t.reference)
    cells_scratch_.push_back(binning.cellOf(c));
  // Only p < alpha matters: the bootstrap stops once it cannot be.
  const int trials = std::max(params_.divergence_trials, 0);
  const int stop_at =
      std::max(1, static_cast<int>(std::ceil(params_.divergence_alpha * (1.0 + trials) - 1e-9)));
  const BootstrapResult r = bootstrap_.run(cells_scratch_, t.window.size(), binning.cellCount(),
                                           trials, params_.divergence_pseudocount, rng_, stop_at);
  h.divergence = r.distance;
  h.p_value = r.p_value;
}

void MapHealthMonitor::closeWindow(Track& t, ColorHealth& h, int64_t time_us) {
  shares_scratch_ = t.frame_shares;
  h.share = quantileOf(shares_scratch_, params_.window_share_quantile);
  h.window_pixels = t.window_pixels;
  const double mean_y = t.window_sum_y / static_cast<double>(std::max<size_t>(t.window_pixels, 1));
  // A black colour's mean Y is a few units: 1 keeps the ratio finite.
  h.luminance_ratio = t.reference.empty() ? 1.0 : mean_y / std::max(t.reference_mean_y, 1.0);
  measureDivergence(t, h);
  clearWindow(t);
  ++h.windows;

  const bool diverged = h.p_value < params_.divergence_alpha;
  t.diverged_windows = diverged ? t.diverged_windows + 1 : 0;
  const ColorHealthState unfailed = t.diverged_windows >= std::max(params_.suspect_windows, 1)
                                        ? ColorHealthState::kSuspect
                                        : ColorHealthState::kHealthy;
  const int baseline_windows = std::max(params_.baseline_windows, 1);
  if (h.windows <= baseline_windows) {
    t.baseline_shares.push_back(h.share);
    if (h.windows == baseline_windows) {
      h.baseline_share = quantileOf(t.baseline_shares, 0.5);
      h.state = unfailed;
    }
    return;
  }

  const bool bad = h.share < h.baseline_share - params_.max_share_drop;
  if (bad) {
    ++h.bad_windows;
    t.good_windows = 0;
    if (h.state != ColorHealthState::kFailed && h.bad_windows >= params_.bad_windows_to_fail) {
      h.state = ColorHealthState::kFailed;
      h.failed_since_us = time_us;
    }
    return;
  }
  h.bad_windows = 0;
  if (h.state == ColorHealthState::kFailed) {
    if (++t.good_windows < params_.good_windows_to_recover) return;
    t.good_windows = 0;
    h.failed_since_us = -1;
  }
  h.state = unfailed;
}

const ColorHealth& MapHealthMonitor::health(int color) const {
  static const ColorHealth kNoColor{};
  return validColor(color, health_.size()) ? health_[static_cast<size_t>(color)] : kNoColor;
}

std::vector<int> MapHealthMonitor::failedColors() const {
  std::vector<int> failed;
  for (size_t c = 0; c < health_.size(); ++c) {
    if (health_[c].state == ColorHealthState::kFailed) failed.push_back(static_cast<int>(c));
  }
  return failed;
}

bool MapHealthMonitor::globalChange() const {
  if (coverage_lost_) return true;
  int with_evidence = 0;
  int failed = 0;
  int darker = 0;
  int brighter = 0;
  const double g = params_.global_luminance_change;
  for (size_t c = 0; c < health_.size(); ++c) {
    const ColorHealth& h = health_[c];
    if (!tracks_[c].learnt || h.windows == 0) continue;
    ++with_evidence;
    if (h.state == ColorHealthState::kFailed) ++failed;
    if (h.luminance_ratio < 1.0 - g) ++darker;
    if (h.luminance_ratio > 1.0 + g) ++brighter;
  }
  if (failed == 0 || with_evidence < 2) return false;
  if (failed >= 2 && failed >= params_.global_fraction * with_evidence) return true;
  return darker == with_evidence || brighter == with_evidence;
}

MapHealthReport MapHealthMonitor::report(int64_t time_us) const {
  return {time_us, health_, globalChange(), lost_, coverage_lost_, coverage_, coverage_baseline_};
}

}  // namespace autochroma::learning
