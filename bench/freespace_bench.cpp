// Free-space classifier benchmarks (seed 001): fitting the GMM with our EM
// beside OpenCV's cv::ml::EM and scikit-learn on the same 10^5 colour samples
// (em_benchmarks.cpp), and classifying a bird-eye image through the compiled
// lookup table.
//
// Flags besides benchmark's own:
//   --dump_em_samples=FILE   write the EM samples as .npy for
//                            scripts/sklearn-em-baseline, and exit;
//   --sklearn_baseline=FILE  that script's --out file: the footer then
//                            compares ours with scikit-learn too.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "base/random.hpp"
#include "bench_support.hpp"
#include "em_benchmarks.hpp"
#include "em_comparison.hpp"
#include "freespace/bird_eye.hpp"
#include "freespace/classifier/histogram_classifier.hpp"
#include "freespace/classifier/lookup_table.hpp"
#include "hal/ycbcr.hpp"

namespace autochroma::bench {
namespace {

// A 500 x 500 bird-eye view: noisy floor with a few walls across it.
std::vector<uint8_t> birdEyeImage(int w, int h, base::Random& rng) {
  std::vector<uint8_t> image(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool wall = (x / 60) % 3 == 1 && (y / 90) % 2 == 0;
      const double base[3] = {wall ? 150.0 : 120.0, wall ? 60.0 : 100.0, wall ? 50.0 : 70.0};
      double rgb[3];
      for (size_t c = 0; c < 3; ++c)
        rgb[c] = rng.normal(base[c], 12.0);
      const auto ycc = hal::rgbToYcbcrExact(rgb[0], rgb[1], rgb[2]);
      uint8_t* p = image.data() +
                   (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 3;
      for (size_t c = 0; c < 3; ++c)
        p[c] = static_cast<uint8_t>(std::clamp(std::lround(ycc[c]), 0L, 255L));
    }
  }
  return image;
}

// A 12^3 RGB histogram of a brownish floor, compiled at Θ = 0.003.
freespace::FreeSpaceTable floorTable(base::Random& rng) {
  std::vector<freespace::Rgb> floor(20000);
  for (freespace::Rgb& p : floor) {
    auto channel = [&](double m) {
      return static_cast<uint8_t>(std::clamp(std::lround(rng.normal(m, 12.0)), 0L, 255L));
    };
    p = {channel(120), channel(100), channel(70)};
  }
  const freespace::PixelClassifier hist =
      freespace::HistogramClassifier::train(freespace::FeatureSpace::kRgb, 12, floor).value();
  return freespace::compileFreeSpaceTable(hist, freespace::Threshold::make(0.003).value());
}

void BM_ClassifyLut500(benchmark::State& state) {
  constexpr int kSize = 500;
  base::Random rng(7);
  const freespace::FreeSpaceTable table = floorTable(rng);
  const std::vector<uint8_t> image = birdEyeImage(kSize, kSize, rng);
  std::vector<uint8_t> mask(static_cast<size_t>(kSize) * kSize);
  for (auto _ : state) {
    auto ok = freespace::classifyImage(table, image.data(), kSize, kSize, 3 * kSize, mask);
    benchmark::DoNotOptimize(mask.data());
    if (!ok) state.SkipWithError(ok.error().c_str());
  }
  state.counters["free_fraction"] =
      static_cast<double>(std::count(mask.begin(), mask.end(), freespace::kTableFree)) /
      static_cast<double>(mask.size());
  state.SetItemsProcessed(state.iterations() * kSize * kSize);
}
BENCHMARK(BM_ClassifyLut500)->Unit(benchmark::kMicrosecond);

// The whole per-frame path: an omni frame (400x400) through the bird-eye
// remap table (eqs. 1-3) into a 500x500 view, then the free-space table.
void BM_BirdEyeRemapClassify500(benchmark::State& state) {
  const auto interpolation = state.range(0) == 0 ? freespace::BirdEyeView::Interpolation::kBilinear
                                                 : freespace::BirdEyeView::Interpolation::kNearest;
  base::Random rng(11);
  const hal::OmniIntrinsics omni;
  const freespace::BirdEyeView view(omni, freespace::BirdEyeParams{});
  hal::Frame frame(omni.width_px, omni.height_px);
  const std::vector<uint8_t> pixels = birdEyeImage(omni.width_px, omni.height_px, rng);
  std::copy(pixels.begin(), pixels.end(), frame.pixels.begin());
  const freespace::FreeSpaceTable table = floorTable(rng);
  cv::Mat be;
  view.remap(frame, be);  // allocates once
  std::vector<uint8_t> mask(static_cast<size_t>(be.rows) * static_cast<size_t>(be.cols));
  for (auto _ : state) {
    view.remap(frame, be, interpolation);
    auto ok = freespace::classifyImage(table, be.ptr<uint8_t>(), be.cols, be.rows, be.step, mask);
    benchmark::DoNotOptimize(mask.data());
    if (!ok) state.SkipWithError(ok.error().c_str());
  }
  state.SetItemsProcessed(state.iterations() * be.rows * be.cols);
}
// 0: bilinear (as training sees it), 1: nearest.
BENCHMARK(BM_BirdEyeRemapClassify500)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  namespace bench = autochroma::bench;
  // Our own flags, taken out before benchmark sees the rest.
  const std::string_view dump_flag = "--dump_em_samples=";
  const std::string_view sklearn_flag = "--sklearn_baseline=";
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg.starts_with(dump_flag)) {
      const std::string path(arg.substr(dump_flag.size()));
      const auto& x = bench::emSamples();
      if (auto ok = bench::em::writeSamplesNpy(x, path); !ok) {
        std::fprintf(stderr, "--dump_em_samples: %s\n", ok.error().c_str());
        return 1;
      }
      std::printf("wrote %lld x %lld samples to %s\n", static_cast<long long>(x.cols()),
                  static_cast<long long>(x.rows()), path.c_str());
      return 0;
    }
    if (arg.starts_with(sklearn_flag)) {
      if (auto ok = bench::useSklearnBaseline(std::string(arg.substr(sklearn_flag.size()))); !ok) {
        std::fprintf(stderr, "%s\n", ok.error().c_str());
        return 1;
      }
      continue;
    }
    argv[kept++] = argv[i];
  }
  argv[kept] = nullptr;
  argc = kept;
  std::vector<bench::Comparison> comparisons = bench::emComparisons();
  comparisons.push_back({"BM_ClassifyLut500", "", 1e6, 500.0 * 500.0, "pixel"});
  comparisons.push_back({"BM_BirdEyeRemapClassify500/0", "", 1e6, 500.0 * 500.0, "pixel"});
  comparisons.push_back({"BM_BirdEyeRemapClassify500/1", "", 1e6, 500.0 * 500.0, "pixel"});
  return bench::runWithSummary(argc, argv, comparisons, bench::printEmFooter);
}
