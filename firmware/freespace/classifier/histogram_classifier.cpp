#include "freespace/classifier/histogram_classifier.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

namespace autochroma::freespace {
namespace {

base::Status checkBins(int bins) {
  if (bins < 1 || bins > HistogramClassifier::kMaxBinsPerChannel) {
    return base::Error{"bins_per_channel: " + std::to_string(bins) + " is outside 1..256"};
  }
  return base::Ok{};
}

size_t binCount(FeatureSpace space, int bins) {
  size_t n = 1;
  for (int d = 0; d < histogramDims(space); ++d)
    n *= static_cast<size_t>(bins);
  return n;
}

uint32_t binOf(double feature, int bins) {
  const int b = static_cast<int>(feature * bins);
  return static_cast<uint32_t>(std::clamp(b, 0, bins - 1));
}

}  // namespace

HistogramClassifier::HistogramClassifier(FeatureSpace space, int bins, std::vector<uint32_t> counts,
                                         uint64_t total)
    : space_(space),
      bins_(bins),
      counts_(std::move(counts)),
      total_(total),
      inv_total_(1.0 / static_cast<double>(total)) {}

uint32_t HistogramClassifier::binIndex(Rgb rgb) const {
  const Feature f = histogramFeature(space_, rgb);
  uint32_t index = 0;
  const auto n = static_cast<uint32_t>(bins_);
  for (size_t d = 0; d < static_cast<size_t>(dims()); ++d)
    index = index * n + binOf(f[d], bins_);
  return index;
}

base::Expected<HistogramClassifier> HistogramClassifier::train(FeatureSpace space,
                                                               int bins_per_channel,
                                                               std::span<const Rgb> free_pixels) {
  if (auto ok = checkBins(bins_per_channel); !ok) return base::Error{ok.error()};
  if (free_pixels.empty()) return base::Error{"free_pixels: the training set is empty"};
  if (free_pixels.size() > std::numeric_limits<uint32_t>::max()) {
    return base::Error{"free_pixels: more than 2^32 - 1 pixels overflow a bin count"};
  }
  // Counts start at zero and are filled through binIndex, so the trained
  // histogram and the classifier can never disagree on binning.
  HistogramClassifier h(space, bins_per_channel,
                        std::vector<uint32_t>(binCount(space, bins_per_channel), 0),
                        free_pixels.size());
  for (const Rgb& p : free_pixels)
    ++h.counts_[h.binIndex(p)];
  return h;
}

base::Expected<HistogramClassifier> HistogramClassifier::fromCounts(FeatureSpace space,
                                                                    int bins_per_channel,
                                                                    std::vector<uint32_t> counts) {
  if (auto ok = checkBins(bins_per_channel); !ok) return base::Error{ok.error()};
  const size_t expected = binCount(space, bins_per_channel);
  if (counts.size() != expected) {
    return base::Error{"counts: " + std::to_string(counts.size()) + " entries, expected " +
                       std::to_string(expected) + " (" + std::to_string(bins_per_channel) + "^" +
                       std::to_string(histogramDims(space)) + ")"};
  }
  const uint64_t total = std::accumulate(counts.begin(), counts.end(), uint64_t{0});
  if (total == 0) return base::Error{"counts: all zero (T_c of eq. 4 would be 0)"};
  return HistogramClassifier(space, bins_per_channel, std::move(counts), total);
}

}  // namespace autochroma::freespace
