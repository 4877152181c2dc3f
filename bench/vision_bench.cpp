// Vision core benchmarks (issue 2): colour-map update, segmentation, regions and
// Algorithm 2, each beside a straightforward baseline run in the same binary.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <random>

#include "bench_support.hpp"
#include "field_models.hpp"
#include "learning/goodness_of_fit.hpp"
#include "vision/color_map.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::bench {
namespace {

using vision::Color3;
using vision::ColorMap;
using vision::ColorMapParams;

struct Fixture {
  sim::SyntheticField training = sim::renderSyntheticField({.seed = 1});
  std::vector<vision::ColorModel> models = fieldModels(training);
  ColorMap map{vision::Quantizer{}, fieldColorNames()};
  Fixture() { map.update(models, ColorMapParams{}); }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_UpdateColorMap(benchmark::State& state) {
  const Fixture& f = fixture();
  ColorMap map(vision::Quantizer{}, fieldColorNames());
  for (auto _ : state) {
    map.update(f.models, ColorMapParams{});
    benchmark::DoNotOptimize(map.cells().data());
  }
  state.counters["cells"] = static_cast<double>(map.cells().size());
}
BENCHMARK(BM_UpdateColorMap)->Unit(benchmark::kMillisecond);

void BM_UpdateColorMap_Baseline(benchmark::State& state) {
  const Fixture& f = fixture();
  ColorMap map(vision::Quantizer{}, fieldColorNames());
  for (auto _ : state) {
    vision::updateColorMapReference(map, f.models, ColorMapParams{});
    benchmark::DoNotOptimize(map.cells().data());
  }
}
BENCHMARK(BM_UpdateColorMap_Baseline)->Unit(benchmark::kMillisecond);

hal::Frame testFrame(int w, int h) {
  return sim::renderSyntheticField({.width_px = w, .height_px = h, .seed = 2}).frame;
}

void BM_Segment(benchmark::State& state) {
  const Fixture& f = fixture();
  const hal::Frame frame =
      testFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  vision::LabelImage labels;
  for (auto _ : state) {
    vision::segment(frame.view(), f.map, labels);
    benchmark::DoNotOptimize(labels.data().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
}
BENCHMARK(BM_Segment)->Args({208, 160})->Args({640, 480})->Unit(benchmark::kMicrosecond);

void BM_Segment_Baseline(benchmark::State& state) {
  const Fixture& f = fixture();
  const hal::Frame frame =
      testFrame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  vision::LabelImage labels;
  for (auto _ : state) {
    vision::segmentByModels(frame.view(), f.models, f.map.quantizer(), ColorMapParams{}, labels);
    benchmark::DoNotOptimize(labels.data().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(1));
}
BENCHMARK(BM_Segment_Baseline)->Args({208, 160})->Args({640, 480})->Unit(benchmark::kMicrosecond);

void BM_SegmentAndRegions(benchmark::State& state) {
  const Fixture& f = fixture();
  const hal::Frame frame = testFrame(208, 160);
  vision::LabelImage labels;
  vision::RegionExtractor extractor;
  for (auto _ : state) {
    vision::segmentAndExtract(frame.view(), f.map, labels, extractor);
    benchmark::DoNotOptimize(extractor.all().data());
  }
  size_t big = 0;
  for (const auto& r : extractor.all())
    big += r.area_px >= 4;
  state.counters["regions"] = static_cast<double>(extractor.all().size());
  state.counters["regions_4px"] = static_cast<double>(big);
  state.counters["runs"] = static_cast<double>(extractor.runs().size());
}
BENCHMARK(BM_SegmentAndRegions)->Unit(benchmark::kMicrosecond);

// The same two steps one after the other, whole frame at a time.
void BM_SegmentThenRegions(benchmark::State& state) {
  const Fixture& f = fixture();
  const hal::Frame frame = testFrame(208, 160);
  vision::LabelImage labels;
  vision::RegionExtractor extractor;
  for (auto _ : state) {
    vision::segment(frame.view(), f.map, labels);
    extractor.extract(labels);
    benchmark::DoNotOptimize(extractor.all().data());
  }
}
BENCHMARK(BM_SegmentThenRegions)->Unit(benchmark::kMicrosecond);

// The usual first attempt: a binary mask per colour and OpenCV's connected
// components with statistics (Wu's algorithm, 4-connectivity).
void BM_SegmentAndRegions_Baseline(benchmark::State& state) {
  const Fixture& f = fixture();
  const hal::Frame frame = testFrame(208, 160);
  vision::LabelImage labels;
  cv::Mat mask(160, 208, CV_8U);
  cv::Mat component;
  cv::Mat stats;
  cv::Mat centroids;
  size_t regions = 0;
  for (auto _ : state) {
    vision::segment(frame.view(), f.map, labels);
    const cv::Mat label_mat(160, 208, CV_8U, labels.data().data());
    regions = 0;
    for (int c = 0; c < f.map.colorCount(); ++c) {
      cv::compare(label_mat, c, mask, cv::CMP_EQ);
      regions += static_cast<size_t>(
          cv::connectedComponentsWithStats(mask, component, stats, centroids, 4, CV_32S) - 1);
    }
    benchmark::DoNotOptimize(regions);
  }
  state.counters["regions"] = static_cast<double>(regions);
}
BENCHMARK(BM_SegmentAndRegions_Baseline)->Unit(benchmark::kMicrosecond);

std::vector<Color3> gofSamples(size_t n) {
  base::Random rng(9);
  std::vector<Color3> s(n);
  for (Color3& c : s) {
    for (size_t i = 0; i < 3; ++i) {
      c.c[i] =
          static_cast<uint8_t>(std::clamp(std::lround(rng.normal(100.0 + 20 * i, 6.0)), 0L, 255L));
    }
  }
  return s;
}

void BM_GoodnessOfFit(benchmark::State& state) {
  const auto samples = gofSamples(static_cast<size_t>(state.range(0)));
  learning::GoodnessOfFit gof({.num_trials = static_cast<int>(state.range(1))});
  base::Random rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(gof.test(samples, rng).p_value);
}
BENCHMARK(BM_GoodnessOfFit)->Args({2000, 100})->Unit(benchmark::kMillisecond);

// Algorithm 2 as first written: copies of the sample sets, bins found by
// searching the edges, histograms in std::map, std:: distributions and a log
// per cell per distance.
double naiveGoodnessOfFit(const std::vector<Color3>& observed, int trials, std::mt19937_64& rng) {
  const size_t n = observed.size();
  std::array<double, 3> mean{};
  std::array<double, 3> var{};
  for (const Color3& s : observed) {
    for (size_t i = 0; i < 3; ++i)
      mean[i] += s.c[i] / static_cast<double>(n);
  }
  for (const Color3& s : observed) {
    for (size_t i = 0; i < 3; ++i)
      var[i] += (s.c[i] - mean[i]) * (s.c[i] - mean[i]) / static_cast<double>(n);
  }
  const int bins = learning::GoodnessOfFit().binsPerChannel(n);
  std::array<std::vector<double>, 3> edges;
  for (size_t i = 0; i < 3; ++i) {
    for (int j = 1; j < bins; ++j) {
      edges[i].push_back(mean[i] +
                         std::sqrt(var[i]) * learning::inverseNormalCdf(double(j) / bins));
    }
  }
  auto histogram = [&](const std::vector<Color3>& set) {
    std::map<int, int> h;
    for (const Color3& s : set) {
      int cell = 0;
      for (size_t i = 0; i < 3; ++i) {
        const auto b =
            std::upper_bound(edges[i].begin(), edges[i].end(), double(s.c[i])) - edges[i].begin();
        cell = cell * bins + static_cast<int>(b);
      }
      ++h[cell];
    }
    return h;
  };
  auto kl = [&](const std::map<int, int>& a, const std::map<int, int>& b) {
    const int cells = bins * bins * bins;
    double d = 0;
    for (int k = 0; k < cells; ++k) {
      const double p = ((a.count(k) ? a.at(k) : 0) + 0.5) / (n + 0.5 * cells);
      const double q = ((b.count(k) ? b.at(k) : 0) + 0.5) / (n + 0.5 * cells);
      d += p * std::log(p / q);
    }
    return d;
  };
  std::vector<Color3> estimated(n);
  std::array<std::normal_distribution<double>, 3> normal{
      std::normal_distribution<double>(mean[0], std::sqrt(var[0])),
      std::normal_distribution<double>(mean[1], std::sqrt(var[1])),
      std::normal_distribution<double>(mean[2], std::sqrt(var[2]))};
  for (Color3& e : estimated) {
    for (size_t i = 0; i < 3; ++i)
      e.c[i] = static_cast<uint8_t>(std::clamp(std::lround(normal[i](rng)), 0L, 255L));
  }
  const double dist = kl(histogram(observed), histogram(estimated));
  std::vector<Color3> data = observed;
  data.insert(data.end(), estimated.begin(), estimated.end());
  std::uniform_int_distribution<size_t> pick(0, data.size() - 1);
  int at_least = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<Color3> set1;
    std::vector<Color3> set2;
    for (size_t k = 0; k < n; ++k)
      set1.push_back(data[pick(rng)]);
    for (size_t k = 0; k < n; ++k)
      set2.push_back(data[pick(rng)]);
    at_least += kl(histogram(set1), histogram(set2)) >= dist;
  }
  return (1.0 + at_least) / (1.0 + trials);
}

void BM_GoodnessOfFit_Baseline(benchmark::State& state) {
  const auto samples = gofSamples(static_cast<size_t>(state.range(0)));
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(naiveGoodnessOfFit(samples, static_cast<int>(state.range(1)), rng));
  }
}
BENCHMARK(BM_GoodnessOfFit_Baseline)->Args({2000, 100})->Unit(benchmark::kMillisecond);

void printMemory(std::ostream& out) {
  const Fixture& f = fixture();
  const auto pixels = pixelsByColor(f.training);
  out << "\nMemory (bytes as stored on the robot)\n";
  for (size_t c = 0; c < f.models.size(); ++c) {
    const auto& m = f.models[c];
    out << "  " << sim::kFieldColorNames[c] << ": " << vision::kindName(m) << ", "
        << vision::storageBytes(m) << " B from " << pixels[c].size() << " pixels";
    if (const auto* h = std::get_if<vision::HistogramModel>(&m)) {
      out << " (" << h->occupiedBins() << " occupied bins, " << (h->isSparse() ? "sparse" : "dense")
          << ")";
    }
    out << "\n";
  }
  // One typical region: the ball, learnt as a histogram instead.
  vision::HistogramModel ball;
  ball.add(pixels[3]);
  out << "  orange ball region as a histogram: " << ball.storageBytes() << " B (limit 65536)\n";
  out << "  GaussianModel: " << vision::GaussianModel::storageBytes() << " B (limit 64)\n";
  out << "  ColorMap: " << f.map.cells().size() * ColorMap::bytesPerCell() << " B ("
      << f.map.quantizer().levels(0) << "^3 cells)\n";
}

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const Comparison comparisons[] = {
      {"BM_UpdateColorMap", "BM_UpdateColorMap_Baseline", 5e6},
      {"BM_Segment/208/160", "BM_Segment_Baseline/208/160", 208 * 160, 208 * 160, "pixel"},
      {"BM_Segment/640/480", "BM_Segment_Baseline/640/480", 640 * 480, 640 * 480, "pixel"},
      {"BM_SegmentAndRegions", "BM_SegmentAndRegions_Baseline", 40e3},
      {"BM_GoodnessOfFit/2000/100", "BM_GoodnessOfFit_Baseline/2000/100", 5e6},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons, autochroma::bench::printMemory);
}
