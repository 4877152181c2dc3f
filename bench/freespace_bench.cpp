// Free-space classifier benchmarks (seed 001): fitting the GMM with our EM
// beside OpenCV's cv::ml::EM on the same 10^5 colour samples, and classifying
// a bird-eye image through the compiled lookup table.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#include <vector>

#include "base/random.hpp"
#include "bench_support.hpp"
#include "freespace/bird_eye.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/histogram_classifier.hpp"
#include "freespace/classifier/lookup_table.hpp"
#include "hal/ycbcr.hpp"

namespace autochroma::bench {
namespace {

using freespace::SampleMatrix;

constexpr size_t kSamples = 100000;

// A floor as the laser labels it: tiles in two shades, the grout between
// them, a shadow and a specular highlight, overlapping, with correlated
// channels (brightness varies more than hue). Features in [0, 1].
SampleMatrix floorSamples() {
  struct Component {
    double weight;
    double r, g, b;
    double sigma;
    double rho;  // channel correlation
  };
  const Component mixture[] = {
      {0.35, 0.55, 0.45, 0.35, 0.045, 0.85}, {0.25, 0.62, 0.50, 0.38, 0.040, 0.80},
      {0.12, 0.40, 0.38, 0.36, 0.030, 0.60}, {0.18, 0.30, 0.25, 0.20, 0.035, 0.90},
      {0.10, 0.82, 0.78, 0.70, 0.030, 0.50},
  };
  base::Random rng(2024);
  SampleMatrix x(3, static_cast<Eigen::Index>(kSamples));
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    double u = rng.uniform();
    size_t k = 0;
    while (k + 1 < std::size(mixture) && u >= mixture[k].weight) {
      u -= mixture[k].weight;
      ++k;
    }
    const Component& c = mixture[k];
    // A shared brightness term gives the correlation rho between channels.
    const double shared = rng.normal();
    const double a = std::sqrt(c.rho);
    const double b = std::sqrt(1.0 - c.rho);
    const double mean[3] = {c.r, c.g, c.b};
    for (Eigen::Index d = 0; d < 3; ++d)
      x(d, i) = mean[d] + c.sigma * (a * shared + b * rng.normal());
  }
  return x;
}

const SampleMatrix& samples() {
  static const SampleMatrix x = floorSamples();
  return x;
}

cv::Mat samplesForOpenCv() {
  const SampleMatrix& x = samples();
  cv::Mat m(static_cast<int>(x.cols()), 3, CV_64F);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < 3; ++j)
      m.at<double>(i, j) = x(j, i);
  }
  return m;
}

// Mean log-likelihood per sample of the last fit of each benchmark, for the footer.
std::map<std::string, double>& likelihoods() {
  static std::map<std::string, double> ll;
  return ll;
}

// The covariance floor (em_fit.hpp) regularises: it lowers the likelihood by
// an amount quadratic in the floor, about 5e-6 nats a sample here at the
// default 1e-6. OpenCV has none (it only clamps eigenvalues at FLT_EPSILON),
// so the like-for-like likelihood is that of the same fit with a floor of
// 1e-9; the timed fit uses the defaults.
constexpr double kLikeForLikeFloor = 1e-9;

void BM_EmFit(benchmark::State& state) {
  const SampleMatrix& x = samples();
  freespace::EmOptions options;  // the defaults: 3 restarts, tolerance 1e-7 per sample
  options.components = static_cast<int>(state.range(0));
  // The first fits in a process are up to 10x slower: their 8 MB of buffers
  // are fresh pages, a fault each, until malloc's mmap threshold adapts and it
  // keeps them. Fixed iteration counts rule out benchmark's own warm-up.
  static const bool warmed = [&x] {
    bool ok = true;
    for (int i = 0; i < 3; ++i)
      ok = ok && freespace::fitGaussianMixture(x, freespace::EmOptions{}).ok();
    return ok;
  }();
  benchmark::DoNotOptimize(warmed);
  double ll = 0.0;
  int iterations = 0;
  for (auto _ : state) {
    auto fit = freespace::fitGaussianMixture(x, options);
    if (!fit) {
      state.SkipWithError(fit.error().c_str());
      return;
    }
    ll = fit.value().mean_log_likelihood;
    iterations = fit.value().iterations;
    // Not DoNotOptimize(ll): with GCC its read-write "+m" form on a double
    // can clobber the value (google/benchmark issue 903, GCC PR 92597).
    benchmark::DoNotOptimize(fit.value().mixture.means().data());
  }
  const std::string k = std::to_string(state.range(0));
  auto& lls = likelihoods();
  if (!lls.count("ours-unfloored/" + k)) {  // untimed, once per K
    freespace::EmOptions unfloored = options;
    unfloored.covariance_floor = kLikeForLikeFloor;
    auto fit = freespace::fitGaussianMixture(x, unfloored);
    if (fit) lls["ours-unfloored/" + k] = fit.value().mean_log_likelihood;
  }
  state.counters["mean_ll"] = ll;
  state.counters["mean_ll_floor1e-9"] = lls["ours-unfloored/" + k];
  state.counters["em_iters"] = iterations;
  lls["ours/" + k] = ll;
}
BENCHMARK(BM_EmFit)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(2);

// cv::ml::EM with full covariances and its default start (k-means++, 10
// attempts) and termination (100 iterations or a relative gain of FLT_EPSILON).
void BM_OpenCvEm(benchmark::State& state) {
  const cv::Mat x = samplesForOpenCv();
  cv::Mat log_likelihoods;
  for (auto _ : state) {
    cv::theRNG().state = 0x12345678;  // its k-means draws from the global RNG
    auto em = cv::ml::EM::create();
    em->setClustersNumber(static_cast<int>(state.range(0)));
    em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
    if (!em->trainEM(x, log_likelihoods, cv::noArray(), cv::noArray())) {
      state.SkipWithError("cv::ml::EM::trainEM failed");
      return;
    }
    benchmark::DoNotOptimize(log_likelihoods.data);
  }
  const double ll = cv::mean(log_likelihoods)[0];
  state.counters["mean_ll"] = ll;
  likelihoods()["opencv/" + std::to_string(state.range(0))] = ll;
}
BENCHMARK(BM_OpenCvEm)->Arg(1)->Arg(3)->Arg(6)->Unit(benchmark::kMillisecond)->Iterations(1);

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

void printLikelihoods(std::ostream& out) {
  out << "\nGMM fit on " << kSamples << " 3-D samples: mean log-likelihood per sample\n"
      << "(target: ours at least 5x faster than OpenCV, and its likelihood equal or better;\n"
      << " like for like, OpenCV having no covariance floor, means ours with floor 1e-9)\n";
  char line[200];
  std::snprintf(line, sizeof line, "  %-4s %14s %14s %14s %14s\n", "K", "ours (1e-6)",
                "ours (1e-9)", "opencv", "1e-9 - opencv");
  out << line;
  const auto& ll = likelihoods();
  for (int k : {1, 3, 6}) {
    const std::string key = std::to_string(k);
    const auto ours = ll.find("ours/" + key);
    const auto like = ll.find("ours-unfloored/" + key);
    const auto theirs = ll.find("opencv/" + key);
    if (ours == ll.end() || like == ll.end() || theirs == ll.end()) continue;
    const double diff = like->second - theirs->second;
    // 1e-7 nats: below OpenCV's own stopping tolerance (FLT_EPSILON relative).
    std::snprintf(line, sizeof line, "  K=%-2d %14.7f %14.7f %14.7f %+14.2e  %s\n", k, ours->second,
                  like->second, theirs->second, diff, diff >= -1e-7 ? "equal or better" : "WORSE");
    out << line;
  }
}

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const Comparison comparisons[] = {
      {"BM_EmFit/1/iterations:2", "BM_OpenCvEm/1/iterations:1", 0},
      {"BM_EmFit/3/iterations:2", "BM_OpenCvEm/3/iterations:1", 0},
      {"BM_EmFit/6/iterations:2", "BM_OpenCvEm/6/iterations:1", 0},
      {"BM_ClassifyLut500", "", 1e6, 500.0 * 500.0, "pixel"},
      {"BM_BirdEyeRemapClassify500/0", "", 1e6, 500.0 * 500.0, "pixel"},
      {"BM_BirdEyeRemapClassify500/1", "", 1e6, 500.0 * 500.0, "pixel"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons,
                                           autochroma::bench::printLikelihoods);
}
