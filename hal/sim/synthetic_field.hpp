// A synthetic camera view of a RoboCup legged field, with a ground-truth label
// for every pixel: the first step of the simulator backend, used by the vision
// benchmarks and the vision demo until the ray-cast renderer (issue 4) exists.
//
// The view holds the paper's nine colours: green carpet with a lighting gradient
// (so it is not one Gaussian), white field lines and beacon pole, a pink/yellow
// beacon, a yellow goal, an orange ball, robots in red and dark blue with black
// shadows, and a beige background wall that no colour claims.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hal/frame.hpp"

namespace autochroma::sim {

// The nine colours of seed 000, in the paper's order.
inline constexpr std::array<std::string_view, 9> kFieldColorNames{
    "pink", "yellow", "blue", "orange", "red", "dark_blue", "white", "green", "black"};
inline constexpr uint8_t kBackground = 0xFF;  // ground truth for "no colour"

struct SyntheticFieldOptions {
  int width_px = 208;  // Aibo ERS-7 camera
  int height_px = 160;
  double noise_sigma = 3.0;         // per channel, in 8-bit units
  double lighting_gradient = 0.25;  // relative brightness change across the carpet
  uint64_t seed = 1;
};

struct SyntheticField {
  hal::Frame frame;            // YCbCr
  std::vector<uint8_t> truth;  // colour index per pixel (kFieldColorNames), or kBackground
};

SyntheticField renderSyntheticField(const SyntheticFieldOptions& options);

}  // namespace autochroma::sim
