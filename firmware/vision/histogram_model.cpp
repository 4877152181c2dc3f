#include "vision/histogram_model.hpp"

#include <algorithm>
#include <string>

namespace autochroma::vision {
namespace {

// [1 2 1] / 4 along one axis; tap -1, 0, +1.
constexpr std::array<double, 3> kBinomialTaps{0.25, 0.5, 0.25};

}  // namespace

HistogramModel::HistogramModel(std::array<uint16_t, 3> bins, HistogramSmoothing smoothing)
    : bins_(bins), smoothing_(smoothing) {
  for (uint16_t& b : bins_)
    b = std::clamp<uint16_t>(b, 1, 256);
}

base::Expected<HistogramModel> HistogramModel::fromBins(std::array<uint16_t, 3> bins,
                                                        HistogramSmoothing smoothing,
                                                        std::span<const Bin> occupied) {
  for (size_t i = 0; i < 3; ++i) {
    if (bins[i] < 1 || bins[i] > 256) {
      return base::Error{"histogram bins[" + std::to_string(i) + "] = " + std::to_string(bins[i]) +
                         " is outside 1..256"};
    }
  }
  if (smoothing != HistogramSmoothing::kNone && smoothing != HistogramSmoothing::kBinomial) {
    return base::Error{"histogram smoothing " + std::to_string(static_cast<int>(smoothing)) +
                       " is unknown"};
  }
  HistogramModel model(bins, smoothing);
  uint32_t previous = 0;
  for (size_t i = 0; i < occupied.size(); ++i) {
    const Bin& b = occupied[i];
    if (b.index >= model.binCount()) {
      return base::Error{"histogram bin " + std::to_string(i) + " has index " +
                         std::to_string(b.index) + " beyond " + std::to_string(model.binCount())};
    }
    if (i > 0 && b.index <= previous) {
      return base::Error{"histogram bin " + std::to_string(i) + " is not in increasing order"};
    }
    if (b.count == 0) {
      return base::Error{"histogram bin " + std::to_string(i) + " has a zero count"};
    }
    previous = b.index;
    model.addToBin(b.index, b.count);
  }
  model.densifyIfSmaller();
  return model;
}

double HistogramModel::binVolume() const {
  return (256.0 / bins_[0]) * (256.0 / bins_[1]) * (256.0 / bins_[2]);
}

std::array<uint32_t, 3> HistogramModel::binCoordinates(uint32_t bin_index) const {
  return {bin_index / (static_cast<uint32_t>(bins_[2]) * bins_[1]),
          (bin_index / bins_[2]) % bins_[1], bin_index % bins_[2]};
}

double HistogramModel::keptSmoothedWeight(uint32_t bin_index) const {
  if (smoothing_ == HistogramSmoothing::kNone) return 1.0;
  const std::array<uint32_t, 3> b = binCoordinates(bin_index);
  double kept = 1.0;
  for (size_t axis = 0; axis < 3; ++axis) {
    double w = 1.0;
    if (b[axis] == 0) w -= kBinomialTaps[0];
    if (b[axis] + 1 == bins_[axis]) w -= kBinomialTaps[2];
    kept *= w;
  }
  return kept;
}

void HistogramModel::addToBin(uint32_t bin_index, uint32_t n) {
  total_ += n;
  smoothed_total_ += keptSmoothedWeight(bin_index) * n;
  if (!sparse_) {
    dense_counts_[bin_index] += n;
    return;
  }
  auto it = std::lower_bound(sparse_bins_.begin(), sparse_bins_.end(), bin_index,
                             [](const Bin& b, uint32_t i) { return b.index < i; });
  if (it != sparse_bins_.end() && it->index == bin_index) {
    it->count += n;
  } else {
    sparse_bins_.insert(it, Bin{bin_index, n});
  }
}

void HistogramModel::densifyIfSmaller() {
  if (!sparse_) return;
  if (sparse_bins_.size() * sizeof(Bin) <= static_cast<size_t>(binCount()) * sizeof(uint32_t)) {
    return;
  }
  dense_counts_.assign(binCount(), 0);
  for (const Bin& b : sparse_bins_)
    dense_counts_[b.index] = b.count;
  sparse_bins_.clear();
  sparse_bins_.shrink_to_fit();
  sparse_ = false;
}

void HistogramModel::add(Color3 sample) {
  addToBin(binIndex(sample), 1);
  densifyIfSmaller();
}

void HistogramModel::add(std::span<const Color3> samples) {
  if (samples.empty()) return;
  std::vector<uint32_t> indices;
  indices.reserve(samples.size());
  for (const Color3& s : samples)
    indices.push_back(binIndex(s));
  std::sort(indices.begin(), indices.end());

  // Run-length the sorted batch, then merge it with the existing sorted bins.
  std::vector<Bin> batch;
  for (uint32_t index : indices) {
    if (!batch.empty() && batch.back().index == index) {
      ++batch.back().count;
    } else {
      batch.push_back(Bin{index, 1});
    }
  }
  for (const Bin& b : batch)
    smoothed_total_ += keptSmoothedWeight(b.index) * b.count;
  total_ += samples.size();

  if (!sparse_) {
    for (const Bin& b : batch)
      dense_counts_[b.index] += b.count;
    return;
  }
  std::vector<Bin> merged;
  merged.reserve(sparse_bins_.size() + batch.size());
  size_t i = 0;
  size_t j = 0;
  while (i < sparse_bins_.size() || j < batch.size()) {
    if (j == batch.size() || (i < sparse_bins_.size() && sparse_bins_[i].index < batch[j].index)) {
      merged.push_back(sparse_bins_[i++]);
    } else if (i == sparse_bins_.size() || batch[j].index < sparse_bins_[i].index) {
      merged.push_back(batch[j++]);
    } else {
      merged.push_back(Bin{batch[j].index, sparse_bins_[i].count + batch[j].count});
      ++i;
      ++j;
    }
  }
  sparse_bins_ = std::move(merged);
  densifyIfSmaller();
}

uint32_t HistogramModel::count(uint32_t bin_index) const {
  if (!sparse_) return bin_index < dense_counts_.size() ? dense_counts_[bin_index] : 0;
  auto it = std::lower_bound(sparse_bins_.begin(), sparse_bins_.end(), bin_index,
                             [](const Bin& b, uint32_t i) { return b.index < i; });
  return (it != sparse_bins_.end() && it->index == bin_index) ? it->count : 0;
}

double HistogramModel::probability(Color3 c) const {
  if (total_ == 0) return 0.0;
  const std::array<uint32_t, 3> b{binOf(0, c[0]), binOf(1, c[1]), binOf(2, c[2])};
  if (smoothing_ == HistogramSmoothing::kNone) {
    return static_cast<double>(count(binIndex(b[0], b[1], b[2]))) / static_cast<double>(total_);
  }
  double mass = 0.0;
  for (int d0 = -1; d0 <= 1; ++d0) {
    for (int d1 = -1; d1 <= 1; ++d1) {
      for (int d2 = -1; d2 <= 1; ++d2) {
        const std::array<int, 3> n{static_cast<int>(b[0]) + d0, static_cast<int>(b[1]) + d1,
                                   static_cast<int>(b[2]) + d2};
        bool inside = true;
        for (size_t a = 0; a < 3; ++a)
          inside = inside && n[a] >= 0 && n[a] < bins_[a];
        if (!inside) continue;
        const double w = kBinomialTaps[static_cast<size_t>(d0 + 1)] *
                         kBinomialTaps[static_cast<size_t>(d1 + 1)] *
                         kBinomialTaps[static_cast<size_t>(d2 + 1)];
        mass += w * count(binIndex(static_cast<uint32_t>(n[0]), static_cast<uint32_t>(n[1]),
                                   static_cast<uint32_t>(n[2])));
      }
    }
  }
  return mass / smoothed_total_;
}

HistogramModel::BinBox HistogramModel::fullBox() const {
  return BinBox{{0, 0, 0}, {bins_[0] - 1U, bins_[1] - 1U, bins_[2] - 1U}, false};
}

HistogramModel::BinBox HistogramModel::support() const {
  BinBox box;
  box.lo = {bins_[0], bins_[1], bins_[2]};
  forEachBin([&](const Bin& b) {
    const auto c = binCoordinates(b.index);
    for (size_t i = 0; i < 3; ++i) {
      box.lo[i] = std::min(box.lo[i], c[i]);
      box.hi[i] = std::max(box.hi[i], c[i]);
    }
    box.empty = false;
  });
  if (!box.empty && smoothing_ != HistogramSmoothing::kNone) {
    for (size_t i = 0; i < 3; ++i) {
      box.lo[i] = box.lo[i] > 0 ? box.lo[i] - 1 : 0;
      box.hi[i] = std::min<uint32_t>(box.hi[i] + 1, bins_[i] - 1U);
    }
  }
  return box;
}

void HistogramModel::probabilities(const BinBox& box, std::vector<float>& out) const {
  out.assign(box.volume(), 0.0F);
  if (total_ == 0 || box.empty) return;
  const std::array<int, 3> lo{static_cast<int>(box.lo[0]), static_cast<int>(box.lo[1]),
                              static_cast<int>(box.lo[2])};
  const std::array<int, 3> hi{static_cast<int>(box.hi[0]), static_cast<int>(box.hi[1]),
                              static_cast<int>(box.hi[2])};
  const size_t n1 = box.extent(1);
  const size_t n2 = box.extent(2);
  auto at = [&](int i0, int i1, int i2) -> float& {
    return out[(static_cast<size_t>(i0 - lo[0]) * n1 + static_cast<size_t>(i1 - lo[1])) * n2 +
               static_cast<size_t>(i2 - lo[2])];
  };
  if (smoothing_ == HistogramSmoothing::kNone) {
    const double inv = 1.0 / static_cast<double>(total_);
    forEachBin([&](const Bin& b) {
      const auto c = binCoordinates(b.index);
      bool inside = true;
      for (size_t i = 0; i < 3; ++i)
        inside = inside && c[i] >= box.lo[i] && c[i] <= box.hi[i];
      if (inside) {
        at(static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])) =
            static_cast<float>(b.count * inv);
      }
    });
    return;
  }
  // Splat each occupied bin into its 3x3x3 neighbourhood: cost is 27 x occupied
  // bins, independent of the (mostly empty) histogram volume.
  const double inv = 1.0 / smoothed_total_;
  forEachBin([&](const Bin& b) {
    const auto c = binCoordinates(b.index);
    const double mass = b.count * inv;
    for (int d0 = -1; d0 <= 1; ++d0) {
      const int i0 = static_cast<int>(c[0]) + d0;
      if (i0 < lo[0] || i0 > hi[0]) continue;
      const double w0 = mass * kBinomialTaps[static_cast<size_t>(d0 + 1)];
      for (int d1 = -1; d1 <= 1; ++d1) {
        const int i1 = static_cast<int>(c[1]) + d1;
        if (i1 < lo[1] || i1 > hi[1]) continue;
        const double w01 = w0 * kBinomialTaps[static_cast<size_t>(d1 + 1)];
        for (int d2 = -1; d2 <= 1; ++d2) {
          const int i2 = static_cast<int>(c[2]) + d2;
          if (i2 < lo[2] || i2 > hi[2]) continue;
          at(i0, i1, i2) += static_cast<float>(w01 * kBinomialTaps[static_cast<size_t>(d2 + 1)]);
        }
      }
    }
  });
}

size_t HistogramModel::occupiedBins() const {
  if (sparse_) return sparse_bins_.size();
  return static_cast<size_t>(
      std::count_if(dense_counts_.begin(), dense_counts_.end(), [](uint32_t c) { return c != 0; }));
}

size_t HistogramModel::storageBytes() const {
  const size_t header = sizeof(bins_) + sizeof(smoothing_) + sizeof(total_);
  return header +
         (sparse_ ? sparse_bins_.size() * sizeof(Bin) : dense_counts_.size() * sizeof(uint32_t));
}

}  // namespace autochroma::vision
