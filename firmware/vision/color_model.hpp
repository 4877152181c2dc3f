// One learnt colour: nothing yet, a Gaussian (eq. 2), or a histogram (eq. 4).
// Algorithm 2 decides which, per colour, online.
#pragma once

#include <string_view>
#include <variant>

#include "vision/gaussian_model.hpp"
#include "vision/histogram_model.hpp"

namespace autochroma::vision {

using ColorModel = std::variant<std::monostate, GaussianModel, HistogramModel>;

inline bool isLearnt(const ColorModel& m) {
  return !std::holds_alternative<std::monostate>(m);
}

inline std::string_view kindName(const ColorModel& m) {
  if (std::holds_alternative<GaussianModel>(m)) return "gaussian";
  if (std::holds_alternative<HistogramModel>(m)) return "histogram";
  return "none";
}

inline size_t storageBytes(const ColorModel& m) {
  if (const auto* g = std::get_if<GaussianModel>(&m)) return g->storageBytes();
  if (const auto* h = std::get_if<HistogramModel>(&m)) return h->storageBytes();
  return 0;
}

}  // namespace autochroma::vision
