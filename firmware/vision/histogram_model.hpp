// A colour as a 3-D histogram (seed 000 eq. 4), for colours a Gaussian cannot fit:
// textured floors, and surfaces with shadows and highlights.
//
// Counts are stored sparsely (sorted bin index and count pairs) while that is
// smaller than a dense array, which it is for anything learnt from a few image
// regions: 5000 pixels occupy at most 5000 of the 262144 default bins.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "vision/color_space.hpp"

namespace autochroma::vision {

enum class HistogramSmoothing : uint8_t {
  kNone = 0,
  // A separable [1 2 1] / 4 kernel along each channel: each sample also counts,
  // at reduced weight, in the 26 neighbouring bins. This is the cheapest
  // operation that lets a histogram generalise to the small illumination shifts
  // between learning and use, which the paper notes histograms otherwise lack.
  kBinomial = 1,
};

class HistogramModel {
 public:
  struct Bin {
    uint32_t index;  // flat bin index, channel 0 slowest
    uint32_t count;
    friend bool operator==(const Bin&, const Bin&) = default;
  };

  // 64 bins a channel: 4 channel values (2 colour-map cells at 7 bits) per bin.
  // Finer bins are empty for the sample counts one learning pose yields.
  static constexpr std::array<uint16_t, 3> kDefaultBins{64, 64, 64};

  explicit HistogramModel(std::array<uint16_t, 3> bins = kDefaultBins,
                          HistogramSmoothing smoothing = HistogramSmoothing::kBinomial);

  // Rebuilds a histogram from stored bins. Refuses bin counts outside 1..256,
  // indices out of range, and unsorted or duplicate indices.
  static base::Expected<HistogramModel> fromBins(std::array<uint16_t, 3> bins,
                                                 HistogramSmoothing smoothing,
                                                 std::span<const Bin> occupied);

  void add(Color3 sample);
  // Sorts the batch once and merges it: much faster than one insert per sample.
  void add(std::span<const Color3> samples);

  const std::array<uint16_t, 3>& bins() const { return bins_; }
  HistogramSmoothing smoothing() const { return smoothing_; }
  uint32_t binCount() const { return static_cast<uint32_t>(bins_[0]) * bins_[1] * bins_[2]; }
  uint64_t total() const { return total_; }  // SumHistVals of eq. 4 (unsmoothed)

  uint32_t binOf(int channel, uint8_t value) const {
    return static_cast<uint32_t>(value) * bins_[static_cast<size_t>(channel)] / 256U;
  }
  uint32_t binIndex(uint32_t b0, uint32_t b1, uint32_t b2) const {
    return (b0 * bins_[1] + b1) * bins_[2] + b2;
  }
  uint32_t binIndex(Color3 c) const {
    return binIndex(binOf(0, c[0]), binOf(1, c[1]), binOf(2, c[2]));
  }
  // Volume of one bin in channel units cubed, to turn mass into density.
  double binVolume() const;

  uint32_t count(uint32_t bin_index) const;
  // Eq. 4: Hist(b1, b2, b3) / SumHistVals, after smoothing if it is enabled.
  double probability(Color3 c) const;
  // Probability per unit volume of colour space, comparable with eq. 2's density.
  double density(Color3 c) const { return probability(c) / binVolume(); }

  // An inclusive box of bins, per channel.
  struct BinBox {
    std::array<uint32_t, 3> lo{};
    std::array<uint32_t, 3> hi{};
    bool empty = true;
    uint32_t extent(size_t axis) const { return empty ? 0 : hi[axis] - lo[axis] + 1; }
    size_t volume() const { return static_cast<size_t>(extent(0)) * extent(1) * extent(2); }
  };
  BinBox fullBox() const;
  // The smallest box holding every bin of non-zero (smoothed) mass.
  BinBox support() const;

  // Fills `out` with the normalised (and smoothed) mass of every bin in `box`,
  // row-major within the box (channel 0 slowest). Over fullBox() it sums to 1
  // (or is all zero when empty). `out` is resized, reusing its capacity.
  void probabilities(const BinBox& box, std::vector<float>& out) const;
  void probabilities(std::vector<float>& out) const { probabilities(fullBox(), out); }

  // Calls f(Bin) for each occupied bin in increasing index order.
  template <typename F>
  void forEachBin(F&& f) const {
    if (sparse_) {
      for (const Bin& b : sparse_bins_)
        f(b);
    } else {
      for (uint32_t i = 0; i < dense_counts_.size(); ++i) {
        if (dense_counts_[i] != 0) f(Bin{i, dense_counts_[i]});
      }
    }
  }

  size_t occupiedBins() const;
  bool isSparse() const { return sparse_; }
  // Bytes of the counts as stored (sparse pairs or dense array) plus the header.
  size_t storageBytes() const;

 private:
  void addToBin(uint32_t bin_index, uint32_t n);
  void densifyIfSmaller();
  std::array<uint32_t, 3> binCoordinates(uint32_t bin_index) const;
  // Smoothed mass a sample in bin (b0, b1, b2) keeps inside the histogram.
  double keptSmoothedWeight(uint32_t bin_index) const;

  std::array<uint16_t, 3> bins_;
  HistogramSmoothing smoothing_;
  uint64_t total_ = 0;
  double smoothed_total_ = 0.0;  // sum of kept smoothed weights, normalises eq. 4
  bool sparse_ = true;
  std::vector<Bin> sparse_bins_;  // sorted by index, counts > 0
  std::vector<uint32_t> dense_counts_;
};

}  // namespace autochroma::vision
