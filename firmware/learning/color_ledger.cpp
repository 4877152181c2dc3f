#include "learning/color_ledger.hpp"

#include <algorithm>
#include <utility>

namespace autochroma::learning {

ColorLedger::ColorLedger(size_t colors, vision::ColorMap& map, const vision::ColorMapParams& params)
    : map_(map), params_(params), models_(colors) {
  std::fill_n(pending_.begin(), std::min(colors, pending_.size()), true);
}

void ColorLedger::learnt(int color, vision::ColorModel model,
                         std::span<const vision::Color3> samples, double p_value) {
  const size_t c = index(color);
  models_[c] = std::move(model);
  // Refinement's reference for which placement shows the colour.
  vision::GaussianModel moments;
  moments.add(samples);
  learnt_mean_[c] = moments.mean();
  ColorRecord& r = records_[c];
  r.p_value = p_value;
  r.samples = samples.size();
  ++r.attempts;
}

bool ColorLedger::refined(int color, std::span<const vision::Color3> samples) {
  const auto* valid = std::get_if<vision::HistogramModel>(&checkpoint_.model);
  if (checkpoint_.color != color || valid == nullptr) return false;
  const size_t c = index(color);
  vision::HistogramModel h = *valid;
  h.add(samples);
  models_[c] = std::move(h);
  checkpoint_.replaced = true;
  records_[c].samples += samples.size();
  ++records_[c].refinements;
  return true;
}

void ColorLedger::publish() {
  map_.update(models_, params_);
}

void ColorLedger::forget(int color) {
  models_[index(color)] = std::monostate{};
  // The map keeps the models it was built from: it drops this one and
  // rebuilds from the rest, as publish() left them.
  map_.remove(static_cast<vision::Label>(color));
}

void ColorLedger::validate(int color, double now_s) {
  known_[index(color)] = true;
  records_[index(color)].learnt_at_s = now_s;
}

void ColorLedger::close(int color, bool valid, double now_s) {
  const size_t c = index(color);
  pending_[c] = false;
  const bool learnt = vision::isLearnt(models_[c]);
  known_[c] = valid && learnt;
  if (known_[c]) records_[c].learnt_at_s = now_s;
  if (!known_[c] && learnt) forget(color);
}

void ColorLedger::closeRefined(int color) {
  rollback(color);
  pending_[index(color)] = false;
}

void ColorLedger::reopen(int color) {
  const size_t c = index(color);
  forget(color);
  known_[c] = false;
  pending_[c] = true;
  records_[c].learnt_at_s = -1.0;
}

void ColorLedger::requeue(int color) {
  pending_[index(color)] = true;
}

void ColorLedger::restore(const RestoredColor& restored) {
  const size_t c = index(restored.color);
  models_[c] = restored.model;
  known_[c] = true;
  pending_[c] = false;
  records_[c] = restored.record;
  // Only refining reads it, and a restored colour is refined only once
  // relearnt, which learns it afresh; a Gaussian's mean is at hand anyway.
  const auto* gaussian = std::get_if<vision::GaussianModel>(&restored.model);
  learnt_mean_[c] = gaussian != nullptr ? gaussian->mean() : vision::Vec3{};
}

std::optional<ValidatedColor> ColorLedger::validated(int color) const {
  const size_t c = index(color);
  if (!known_[c]) return std::nullopt;
  if (checkpoint_.color == color && checkpoint_.replaced)
    return ValidatedColor{checkpoint_.model, checkpoint_.record};
  return ValidatedColor{models_[c], records_[c]};
}

void ColorLedger::checkpoint(int color) {
  checkpoint_.color = color;
  checkpoint_.model = models_[index(color)];
  checkpoint_.record = records_[index(color)];
  checkpoint_.replaced = false;
}

void ColorLedger::rollback(int color) {
  if (checkpoint_.color != color || !checkpoint_.replaced) return;
  models_[index(color)] = checkpoint_.model;
  records_[index(color)] = checkpoint_.record;
  publish();
  checkpoint_.replaced = false;
}

}  // namespace autochroma::learning
