// Colour models learnt from the ground truth of a synthetic field view: the
// realistic inputs of the vision benchmarks (7 Gaussians, 2 histograms).
#pragma once

#include <vector>

#include "sim/synthetic_field.hpp"
#include "vision/color_model.hpp"

namespace autochroma::bench {

// Pixels of each ground-truth colour.
inline std::vector<std::vector<vision::Color3>> pixelsByColor(const sim::SyntheticField& field) {
  std::vector<std::vector<vision::Color3>> out(sim::kFieldColorNames.size());
  for (size_t i = 0; i < field.truth.size(); ++i) {
    if (field.truth[i] == sim::kBackground) continue;
    const uint8_t* px = field.frame.pixels.data() + 3 * i;
    out[field.truth[i]].push_back(vision::Color3{{px[0], px[1], px[2]}});
  }
  return out;
}

// Green (the lit carpet) and white as histograms, the others as Gaussians.
inline std::vector<vision::ColorModel> fieldModels(const sim::SyntheticField& field) {
  const auto pixels = pixelsByColor(field);
  std::vector<vision::ColorModel> models(pixels.size());
  for (size_t c = 0; c < pixels.size(); ++c) {
    const auto name = sim::kFieldColorNames[c];
    if (name == "green" || name == "white") {
      vision::HistogramModel h;
      h.add(pixels[c]);
      models[c] = std::move(h);
    } else {
      vision::GaussianModel g;
      g.add(pixels[c]);
      models[c] = g;
    }
  }
  return models;
}

inline std::vector<std::string> fieldColorNames() {
  return {sim::kFieldColorNames.begin(), sim::kFieldColorNames.end()};
}

}  // namespace autochroma::bench
