// What the portability tests write on every architecture, from constants
// alone: a colour map, and a state directory's files. Nothing here is learnt
// or random, so the bytes written are the format's, and any difference
// between two architectures' files is one of the format's or the code's.
//
// The values are chosen so that every stored double is exact (a variance
// times a power-of-two count, divided back, is the same double) and every
// multi-byte field has distinct bytes, so a byte-order mistake cannot hide.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/pose.hpp"
#include "learning/color_ledger.hpp"
#include "state/journal.hpp"
#include "state/state_directory.hpp"
#include "vision/color_map.hpp"
#include "vision/color_model.hpp"

namespace autochroma::portability {

// The architecture this binary was built for, in Debian's names: the
// subdirectory of testdata/portability/ its golden files go to.
inline std::string hostArchitecture() {
#if defined(__x86_64__)
  return "amd64";
#elif defined(__aarch64__)
  return "arm64";
#elif defined(__arm__)
  return "armhf";
#else
  return "unknown";
#endif
}

// A map of uneven bits per channel (4096 cells), every label and 0xFF used.
inline vision::ColorMap patternedColorMap() {
  vision::Quantizer quantizer;
  quantizer.bits = {3, 4, 5};
  vision::ColorMap map(quantizer, {"green", "orange", "pink-2", "field_white"},
                       vision::ColorSpace::kYCbCr);
  auto cells = map.mutableCells();
  for (uint32_t i = 0; i < cells.size(); ++i) {
    const uint32_t k = (i * 2654435761U) >> 29;  // 0..7, well mixed
    cells[i] = k < 4 ? static_cast<vision::Label>(k) : vision::kUnlabeled;
  }
  return map;
}

inline state::WorldIdentity sampleIdentity() {
  return {"lab", "gausshist", {"green", "orange", "pink", "yellow"}};
}

inline vision::ColorModel greenGaussian() {
  return vision::GaussianModel::fromParameters({120.25, 90.5, 80.125}, {9.5, 4.25, 30.0625}, 256);
}

inline vision::ColorModel pinkGaussian() {
  return vision::GaussianModel::fromParameters({200.75, 130.5, 170.0}, {16.0, 2.5, 7.75}, 1024);
}

inline vision::ColorModel orangeHistogram() {
  const std::vector<vision::HistogramModel::Bin> bins = {
      {0x0123, 7}, {0x0456, 70000}, {0x0789, 1}, {0x0ABC, 513}, {0x0FFF, 65536}};
  return vision::HistogramModel::fromBins({16, 16, 16}, vision::HistogramSmoothing::kBinomial, bins)
      .value();
}

// `samples` is also what a model file gives as a Gaussian's count (the
// message's samples field), so it is each model's own count.
inline learning::ColorRecord sampleRecord(size_t samples, int attempts, double learnt_at_s) {
  learning::ColorRecord r;
  r.p_value = 0.1875;
  r.samples = samples;
  r.attempts = attempts;
  r.refinements = attempts - 1;
  r.learnt_at_s = learnt_at_s;
  return r;
}

inline const hal::Pose2D kGreenPose{1.5, -0.25, 3.0625};
inline const hal::Pose2D kOrangePose{-2.125, 0.75, -1.5};
inline const hal::Pose2D kPinkPose{0.5, 2.0, -0.75};
inline constexpr int64_t kWallClock = 0x12345678;  // Unix seconds, distinct bytes
inline const std::string kParamsText = "CL_TIME_S=20\nCL_SIGMA_GATE=4\n";

// The map the state directory's colormap.bin holds: built by the firmware's
// own update() from the two models the directory keeps.
inline vision::ColorMap mapFromModels() {
  vision::Quantizer quantizer;
  quantizer.bits = {4, 5, 5};
  vision::ColorMap map(quantizer, sampleIdentity().colors);
  std::vector<vision::ColorModel> models(4);
  models[0] = greenGaussian();
  models[1] = orangeHistogram();
  map.update(models, vision::ColorMapParams{});
  return map;
}

// The files writeSampleState leaves (besides the lock), relative to its
// directory: pink was validated, then forgotten, so its model file is gone.
inline const std::vector<std::string> kStateFiles = {
    "journal.bin", "models/green-0.bin", "models/orange-1.bin", "params.bin", "colormap.bin"};

// Saves, through the firmware's StateDirectory, what a short run would:
// three colours validated, one forgotten, the parameters and the map.
inline base::Status writeSampleState(const std::string& dir) {
  state::RestoredState restored;
  auto opened = state::StateDirectory::open(dir, sampleIdentity(), false, restored);
  if (!opened) return base::Error{opened.error()};
  state::StateDirectory& state = *opened.value();
  if (auto s = state.commitValidated(0, greenGaussian(), sampleRecord(256, 1, 5.5), kGreenPose,
                                     kWallClock);
      !s)
    return s;
  if (auto s = state.commitValidated(1, orangeHistogram(), sampleRecord(136057, 2, 9.25),
                                     kOrangePose, kWallClock + 1);
      !s)
    return s;
  if (auto s = state.commitValidated(2, pinkGaussian(), sampleRecord(1024, 3, 12.0), kPinkPose,
                                     kWallClock + 2);
      !s)
    return s;
  if (auto s = state.commitForgotten(2, kWallClock + 3); !s) return s;
  if (auto s = state.saveParams(kParamsText); !s) return s;
  return state.saveColorMap(mapFromModels());
}

}  // namespace autochroma::portability
