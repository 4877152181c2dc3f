#include "vision/regions.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cstring>
#include <limits>

namespace autochroma::vision {
namespace {

constexpr uint64_t kEveryByte = 0x0101010101010101ULL;

// Bit k set iff byte k (in memory order) of `word` is nonzero.
unsigned nonzeroByteMask(uint64_t word) {
  uint64_t t = word | (word >> 4);
  t |= t >> 2;
  t |= t >> 1;
  t &= kEveryByte;  // bit 0 of each byte: was the byte nonzero
  return static_cast<unsigned>((t * 0x0102040810204080ULL) >> 56);
}

constexpr uint64_t kEveryLane16 = 0x0001000100010001ULL;

// For each 8-bit mask, the positions of its set bits in ascending order, as
// eight 16-bit lanes (two words); lanes past the popcount are don't-care.
using OffsetTable = std::array<std::array<uint64_t, 2>, 256>;
constexpr OffsetTable makeChangeOffsets() {
  OffsetTable table{};
  for (unsigned mask = 0; mask < 256; ++mask) {
    int lane = 0;
    for (unsigned bit = 0; bit < 8; ++bit) {
      if ((mask >> bit) & 1U) {
        table[mask][static_cast<size_t>(lane / 4)] |= static_cast<uint64_t>(bit)
                                                      << (16 * (lane % 4));
        ++lane;
      }
    }
  }
  return table;
}
constexpr OffsetTable kChangeOffsets = makeChangeOffsets();

int32_t findRoot(Run* runs, int32_t i) {
  int32_t root = i;
  while (runs[root].parent != root)
    root = runs[root].parent;
  // Path compression keeps later finds on this component near constant time.
  while (runs[i].parent != root) {
    const int32_t next = runs[i].parent;
    runs[i].parent = root;
    i = next;
  }
  return root;
}

// Linking to the smaller index keeps every root the component's first run in
// raster order, which gatherStats() relies on to finish in one forward pass.
void unite(Run* runs, int32_t a, int32_t b) {
  const int32_t root_a = findRoot(runs, a);
  const int32_t root_b = findRoot(runs, b);
  if (root_a < root_b) {
    runs[root_b].parent = root_a;
  } else if (root_b < root_a) {
    runs[root_a].parent = root_b;
  }
}

// CMVision's ConnectComponents: both rows' runs are sorted by x and disjoint, so
// whichever run ends first can touch nothing further along the other row.
void connectRows(Run* runs, int32_t prev, int32_t prev_end, int32_t cur, int32_t cur_end) {
  while (prev < prev_end && cur < cur_end) {
    const Run& above = runs[prev];
    const Run& below = runs[cur];
    // Strict overlap of half-open intervals: runs that only touch at a corner
    // are diagonal neighbours, which 4-connectivity does not join.
    if (above.color == below.color && above.x_begin < below.x_end && below.x_begin < above.x_end) {
      // Until its first overlap a current-row run is a singleton, so it can
      // join the other root directly instead of paying for a second find.
      if (runs[cur].parent == cur) {
        runs[cur].parent = findRoot(runs, prev);
      } else {
        unite(runs, prev, cur);
      }
    }
    const int16_t above_end = above.x_end;
    const int16_t below_end = below.x_end;
    if (above_end <= below_end) ++prev;
    if (below_end <= above_end) ++cur;
  }
}

}  // namespace

void RegionExtractor::extract(const LabelImage& labels, const RegionOptions& options) {
  begin(labels.width(), labels.height(), options.include_unlabeled);
  for (int y = 0; y < labels.height() && labels.width() > 0; ++y)
    addRow(labels.row(y));
  finish(options);
}

void RegionExtractor::begin(int width, int height, bool include_unlabeled) {
  // Run coordinates are int16; larger frames would wrap silently.
  assert(width <= std::numeric_limits<int16_t>::max());
  assert(height <= std::numeric_limits<int16_t>::max());
  const bool empty = width <= 0 || height <= 0;
  reserveFor(empty ? 0 : static_cast<size_t>(width) * static_cast<size_t>(height));
  run_count_ = 0;
  starts_.resize(static_cast<size_t>(std::max(width, 0)) + 9);
  stats_.clear();
  width_ = empty ? 0 : width;
  next_row_ = 0;
  prev_row_begin_ = 0;
  include_unlabeled_ = include_unlabeled;
}

void RegionExtractor::addRow(const Label* row) {
  const int y = next_row_++;
  const auto cur_begin = static_cast<int32_t>(run_count_);
  // Where the label changes, eight positions at a time: a word that differs
  // from itself shifted by one byte marks each change with a nonzero byte, and
  // a table turns the mask of those bytes into their positions. No branch per
  // run boundary, which is what a byte-by-byte scan mispredicts on.
  uint16_t* starts = starts_.data();
  int n = 0;
  if (width_ > 0) starts[n++] = 0;
  int x = 1;
  if constexpr (std::endian::native == std::endian::little) {
    for (; x + 8 <= width_; x += 8) {
      uint64_t here = 0;
      uint64_t before = 0;
      std::memcpy(&here, row + x, 8);
      std::memcpy(&before, row + x - 1, 8);
      const uint64_t changed = here ^ before;
      if (changed == 0) continue;  // inside a long run: well predicted
      const unsigned mask = nonzeroByteMask(changed);
      const uint64_t base = kEveryLane16 * static_cast<uint64_t>(x);
      const uint64_t lo = kChangeOffsets[mask][0] + base;
      const uint64_t hi = kChangeOffsets[mask][1] + base;
      std::memcpy(starts + n, &lo, 8);
      std::memcpy(starts + n + 4, &hi, 8);
      n += std::popcount(mask);
    }
  }
  for (; x < width_; ++x) {
    starts[n] = static_cast<uint16_t>(x);
    n += row[x] != row[x - 1];
  }
  starts[n] = static_cast<uint16_t>(width_);

  Run* runs = runs_.data();
  size_t count = run_count_;
  for (int i = 0; i < n; ++i) {
    const Label color = row[starts[i]];
    runs[count] = Run{.x_begin = static_cast<int16_t>(starts[i]),
                      .x_end = static_cast<int16_t>(starts[i + 1]),
                      .y = static_cast<int16_t>(y),
                      .color = color,
                      .parent = static_cast<int32_t>(count)};
    // Unlabelled runs are written and then overwritten: a branch-free skip.
    count += static_cast<size_t>(color != kUnlabeled || include_unlabeled_);
  }
  run_count_ = count;
  const auto cur_end = static_cast<int32_t>(run_count_);
  connectRows(runs_.data(), prev_row_begin_, cur_begin, cur_begin, cur_end);
  prev_row_begin_ = cur_begin;
}

void RegionExtractor::finish(const RegionOptions& options) {
  gatherStats();
  groupAndSort(options);
}

std::span<const Region> RegionExtractor::regions(Label color) const {
  if (color_begin_.empty()) return {};
  const uint32_t begin = color_begin_[color];
  const uint32_t end = color_begin_[static_cast<size_t>(color) + 1];
  return std::span<const Region>(regions_).subspan(begin, end - begin);
}

// Sized for the worst case, a frame where every pixel is its own run and its
// own region, so no later frame of at most this many pixels can outgrow them.
void RegionExtractor::reserveFor(size_t pixels) {
  if (color_begin_.empty()) color_begin_.assign(257, 0);
  if (pixels <= reserved_px_) return;
  runs_.resize(pixels);
  stats_.reserve(pixels);
  order_.reserve(pixels);
  regions_.reserve(pixels);
  region_of_root_.resize(pixels);
  reserved_px_ = pixels;
}

void RegionExtractor::gatherStats() {
  Run* runs = runs_.data();
  const auto count = static_cast<int32_t>(run_count_);
  for (int32_t i = 0; i < count; ++i) {
    Run& run = runs[i];
    const auto x_last = static_cast<int16_t>(run.x_end - 1);
    RegionStats* stats = nullptr;
    if (run.parent == i) {
      const auto slot = static_cast<int32_t>(stats_.size());
      region_of_root_[static_cast<size_t>(i)] = slot;
      // A root is its region's first run, so it fixes y_min and starts the box.
      stats = &stats_.emplace_back(RegionStats{.x_min = run.x_begin,
                                               .y_min = run.y,
                                               .x_max = x_last,
                                               .y_max = run.y,
                                               .color = run.color});
    } else {
      // Parents precede their children, so this run's parent already points
      // straight at the root; one hop finishes the compression.
      run.parent = runs[run.parent].parent;
      stats = &stats_[static_cast<size_t>(region_of_root_[static_cast<size_t>(run.parent)])];
      stats->x_min = std::min(stats->x_min, run.x_begin);
      stats->x_max = std::max(stats->x_max, x_last);
      stats->y_max = run.y;  // runs arrive in raster order
    }
    const int32_t length = run.x_end - run.x_begin;
    stats->area_px += length;
    stats->run_count += 1;
    // Arithmetic series x_begin..x_last; the product is always even.
    stats->sum_x += static_cast<int64_t>(run.x_begin + x_last) * length / 2;
    stats->sum_y += static_cast<int64_t>(run.y) * length;
  }
}

void RegionExtractor::groupAndSort(const RegionOptions& options) {
  // Counting sort by colour: linear, stable and allocation-free.
  std::fill(color_begin_.begin(), color_begin_.end(), 0U);
  for (const RegionStats& stats : stats_) {
    if (stats.area_px >= options.min_area_px) ++color_begin_[static_cast<size_t>(stats.color) + 1];
  }
  for (size_t c = 1; c < color_begin_.size(); ++c) {
    color_begin_[c] += color_begin_[c - 1];
  }

  order_.resize(color_begin_.back());
  std::array<uint32_t, 256> cursor{};
  std::copy_n(color_begin_.begin(), cursor.size(), cursor.begin());
  const auto slots = static_cast<int32_t>(stats_.size());
  for (int32_t slot = 0; slot < slots; ++slot) {
    const RegionStats& stats = stats_[static_cast<size_t>(slot)];
    if (stats.area_px >= options.min_area_px) order_[cursor[stats.color]++] = slot;
  }

  // Distinct regions can share area, y_min and x_min, so the slot (raster order
  // of the first pixel) makes the order total and the output reproducible.
  const auto before = [this](int32_t a, int32_t b) {
    const RegionStats& sa = stats_[static_cast<size_t>(a)];
    const RegionStats& sb = stats_[static_cast<size_t>(b)];
    if (sa.area_px != sb.area_px) return sa.area_px > sb.area_px;
    if (sa.y_min != sb.y_min) return sa.y_min < sb.y_min;
    if (sa.x_min != sb.x_min) return sa.x_min < sb.x_min;
    return a < b;
  };
  for (size_t c = 0; c + 1 < color_begin_.size(); ++c) {
    const auto first = order_.begin() + color_begin_[c];
    const auto last = order_.begin() + color_begin_[c + 1];
    if (last - first > 1) std::sort(first, last, before);
  }

  regions_.clear();
  for (const int32_t slot : order_) {
    const RegionStats& stats = stats_[static_cast<size_t>(slot)];
    const double area = stats.area_px;
    regions_.push_back(
        Region{.color = stats.color,
               .area_px = stats.area_px,
               .x_min = stats.x_min,
               .y_min = stats.y_min,
               .x_max = stats.x_max,
               .y_max = stats.y_max,
               .centroid_x = static_cast<float>(static_cast<double>(stats.sum_x) / area),
               .centroid_y = static_cast<float>(static_cast<double>(stats.sum_y) / area),
               .run_count = stats.run_count});
  }
}

}  // namespace autochroma::vision
