#include "perception/candidate_search.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::perception {

void CandidateSearch::prepare(const hal::FrameView& frame, const vision::LabelImage& labels) {
  w_ = frame.width_px;
  h_ = frame.height_px;
  const size_t stride = static_cast<size_t>(w_) + 1;
  const size_t n = stride * (static_cast<size_t>(h_) + 1);
  for (auto& s : sum_)
    s.assign(n, 0.0);
  sq_.assign(n, 0.0);
  unl_.assign(n, 0.0);
  for (int y = 0; y < h_; ++y) {
    const uint8_t* px = frame.row(y);
    double row[3] = {0, 0, 0};
    double row_sq = 0;
    double row_unl = 0;
    for (int x = 0; x < w_; ++x, px += 3) {
      for (int c = 0; c < 3; ++c) {
        row[c] += px[c];
        row_sq += static_cast<double>(px[c]) * px[c];
      }
      row_unl += labels.at(x, y) == vision::kUnlabeled ? 1.0 : 0.0;
      const size_t i = (static_cast<size_t>(y) + 1) * stride + static_cast<size_t>(x) + 1;
      const size_t up = i - stride;
      for (int c = 0; c < 3; ++c)
        sum_[c][i] = sum_[c][up] + row[c];
      sq_[i] = sq_[up] + row_sq;
      unl_[i] = unl_[up] + row_unl;
    }
  }
}

CandidateSearch::Sums CandidateSearch::sums(const planning::ImageBox& b) const {
  const size_t stride = static_cast<size_t>(w_) + 1;
  const auto at = [&](const std::vector<double>& v) {
    const auto i = [&](int x, int y) {
      return static_cast<size_t>(y) * stride + static_cast<size_t>(x);
    };
    return v[i(b.x1, b.y1)] - v[i(b.x0, b.y1)] - v[i(b.x1, b.y0)] + v[i(b.x0, b.y0)];
  };
  Sums s;
  s.n = static_cast<double>(b.area());
  for (int c = 0; c < 3; ++c)
    s.s[c] = at(sum_[c]);
  s.sq = at(sq_);
  s.unlabeled = at(unl_);
  return s;
}

double CandidateSearch::variance(const Sums& s) {
  double var = s.sq / s.n;
  for (int c = 0; c < 3; ++c)
    var -= (s.s[c] / s.n) * (s.s[c] / s.n);
  return std::max(var, 0.0);  // rounding can take it just below 0
}

double CandidateSearch::lightScaledDistance2(const Sums& s, const std::array<double, 3>& ref) {
  const double gain = (s.s[0] / s.n) / std::max(ref[0], 1.0);
  double d2 = 0;
  for (int c = 1; c < 3; ++c) {
    const double d = (s.s[c] / s.n - 128.0) - gain * (ref[c] - 128.0);
    d2 += d * d;
  }
  return d2;
}

bool CandidateSearch::nearReference(const Sums& s, const CandidateSearchParams& params) {
  if (!params.use_reference) return true;
  return lightScaledDistance2(s, params.reference) <=
         params.reference_distance * params.reference_distance;
}

planning::ImageBox CandidateSearch::trimCutEdges(const planning::ImageBox& b,
                                                 double trim_distance) const {
  const int bw = b.x1 - b.x0;
  const int bh = b.y1 - b.y0;
  // Which sides the image cuts the ring of, as ringContrast() builds it.
  const RingDepth ring = ringDepth(b);
  const bool cut[4] = {(b.x0 - ring.x) < 0, (b.x1 + ring.x) > w_, (b.y0 - ring.y) < 0,
                       (b.y1 + ring.y) > h_};
  const Sums core_sums = sums({b.x0 + bw / 4, b.y0 + bh / 4, b.x1 - bw / 4, b.y1 - bh / 4});
  if (core_sums.n <= 0) return b;
  const std::array<double, 3> core{core_sums.s[0] / core_sums.n, core_sums.s[1] / core_sums.n,
                                   core_sums.s[2] / core_sums.n};
  const double limit2 = trim_distance * trim_distance;
  const auto off = [&](const planning::ImageBox& strip) {
    return lightScaledDistance2(sums(strip), core) > limit2;
  };
  planning::ImageBox t = b;
  while (cut[0] && 2 * (t.x1 - t.x0) > bw && off({t.x0, t.y0, t.x0 + 1, t.y1}))
    ++t.x0;
  while (cut[1] && 2 * (t.x1 - t.x0) > bw && off({t.x1 - 1, t.y0, t.x1, t.y1}))
    --t.x1;
  while (cut[2] && 2 * (t.y1 - t.y0) > bh && off({t.x0, t.y0, t.x1, t.y0 + 1}))
    ++t.y0;
  while (cut[3] && 2 * (t.y1 - t.y0) > bh && off({t.x0, t.y1 - 1, t.x1, t.y1}))
    --t.y1;
  return t;
}

CandidateMatch CandidateSearch::inPlace(const planning::ImageBox& predicted,
                                        double min_unlabeled_fraction) const {
  CandidateMatch m;
  if (predicted.empty() || w_ == 0) return m;
  const Sums s = sums(predicted);
  m.box = predicted;
  m.sigma = std::sqrt(variance(s) / 3.0);
  m.found = s.unlabeled >= min_unlabeled_fraction * s.n;
  return m;
}

CandidateSearch::Contrast CandidateSearch::ringContrast(const planning::ImageBox& b,
                                                        const Sums& inside, double open_contrast,
                                                        bool open_ends) const {
  const RingDepth depth = ringDepth(b);
  const int gx = depth.x;
  const int gy = depth.y;
  const planning::ImageBox sides[4] = {{std::max(0, b.x0 - gx), b.y0, b.x0, b.y1},    // left
                                       {b.x1, b.y0, std::min(w_, b.x1 + gx), b.y1},   // right
                                       {b.x0, std::max(0, b.y0 - gy), b.x1, b.y0},    // above
                                       {b.x0, b.y1, b.x1, std::min(h_, b.y1 + gy)}};  // below
  const auto distance2 = [&inside](const Sums& o) {
    double d2 = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = inside.s[c] / inside.n - o.s[c] / o.n;
      d2 += d * d;
    }
    return d2;
  };
  Contrast out;
  out.ring2 = out.weakest_side2 = open_contrast * open_contrast;
  Sums ring;
  bool any_side = false;
  for (int k = 0; k < 4; ++k) {
    const planning::ImageBox& side = sides[k];
    if (side.empty()) continue;
    const Sums o = sums(side);
    // A side strip a pixel or two deep says little; the ring still counts it.
    if (o.n >= 0.05 * inside.n && !(open_ends && k < 2)) {
      out.weakest_side2 = any_side ? std::min(out.weakest_side2, distance2(o)) : distance2(o);
      any_side = true;
    }
    ring.n += o.n;
    for (int c = 0; c < 3; ++c)
      ring.s[c] += o.s[c];
  }
  if (ring.n >= 0.1 * inside.n) out.ring2 = distance2(ring);
  return out;
}

CandidateMatch CandidateSearch::refine(const planning::ImageBox& predicted,
                                       const CandidateSearchParams& params) const {
  CandidateMatch best;
  if (predicted.empty() || w_ == 0) return best;
  const int bw = predicted.x1 - predicted.x0;
  const int bh = predicted.y1 - predicted.y0;
  const double reach_x = std::min(bw * params.search_x, w_ * params.max_shift_fraction);
  const int step_x = std::max(1, static_cast<int>(reach_x) / params.steps);
  const int step_y = std::max(1, static_cast<int>(bh * params.search_y) / params.steps);
  double best_score = 0;
  for (int j = -params.steps; j <= params.steps; ++j) {
    for (int i = -params.steps; i <= params.steps; ++i) {
      planning::ImageBox b{predicted.x0 + i * step_x, predicted.y0 + j * step_y,
                           predicted.x1 + i * step_x, predicted.y1 + j * step_y};
      b.x0 = std::clamp(b.x0, 0, w_);
      b.x1 = std::clamp(b.x1, 0, w_);
      b.y0 = std::clamp(b.y0, 0, h_);
      b.y1 = std::clamp(b.y1, 0, h_);
      // Mostly inside the image, so the statistics are of the object.
      if (b.area() * 2 < bw * bh) continue;
      b = trimCutEdges(b, params.trim_distance);
      const Sums s = sums(b);
      if (s.unlabeled < params.min_unlabeled_fraction * s.n || !nearReference(s, params)) continue;
      const double var = variance(s);
      const Contrast contrast = ringContrast(b, s, params.open_contrast, params.open_ends);
      // An object that fills most of the view (a corridor's wall, the floor)
      // has little around it to stand out from, and may match it by design.
      const bool fills_view = bw * bh >= params.fills_view_fraction * w_ * h_;
      const double min2 = params.min_contrast * params.min_contrast;
      if (!fills_view &&
          (contrast.ring2 < min2 || contrast.weakest_side2 < min2 * params.side_share))
        continue;
      const double dx = static_cast<double>(i * step_x) / bw;
      const double dy = static_cast<double>(j * step_y) / bh;
      const double score = (var + params.noise_var) / (contrast.ring2 + params.noise_var) *
                           (1.0 + params.drift_penalty * (dx * dx + dy * dy));
      if (!best.found || score < best_score) {
        best_score = score;
        best = {b, std::sqrt(var / 3.0), true};
      }
    }
  }
  return best;
}

}  // namespace autochroma::perception
