// Connected regions of one colour, CMVision-style (Bruce, Balch and Veloso 2000):
// run-length encode each row, merge 4-connected runs of the same colour across
// adjacent rows with union-find, then gather per-region statistics in one pass
// over the runs. Unlabelled pixels form no regions unless asked
// (RegionOptions::include_unlabeled).
//
// All buffers are members sized on first use, so after the first frame of a
// given size extract() performs no heap allocation.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "vision/color_map.hpp"
#include "vision/label_image.hpp"

namespace autochroma::vision {

// A horizontal run of one colour: pixels [x_begin, x_end) of row y.
struct Run {
  int16_t x_begin = 0;
  int16_t x_end = 0;
  int16_t y = 0;
  Label color = kUnlabeled;
  int32_t parent = 0;  // union-find link, an index into the run array
};

struct Region {
  Label color = kUnlabeled;
  int32_t area_px = 0;
  // Inclusive bounding box.
  int16_t x_min = 0;
  int16_t y_min = 0;
  int16_t x_max = 0;
  int16_t y_max = 0;
  float centroid_x = 0.0F;  // mean pixel x, pixel centres at integers
  float centroid_y = 0.0F;
  int32_t run_count = 0;

  int width() const { return x_max - x_min + 1; }
  int height() const { return y_max - y_min + 1; }
};

struct RegionOptions {
  int32_t min_area_px = 1;  // regions smaller than this are dropped
  // Also find regions of unlabelled pixels (as colour kUnlabeled): the
  // candidate region of a colour not yet learnt is one of these.
  bool include_unlabeled = false;
};

class RegionExtractor {
 public:
  // Finds the regions of `labels`. Results stay valid until the next call.
  void extract(const LabelImage& labels, const RegionOptions& options = {});

  // The same, one row at a time, so that a caller can feed each row while it is
  // still in L1 (segmentAndExtract does): begin(), addRow() for y = 0, 1, ...,
  // height - 1, then finish(). extract() is exactly this sequence.
  void begin(int width, int height, bool include_unlabeled = false);
  void addRow(const Label* row);
  void finish(const RegionOptions& options = {});

  // Regions of one colour, largest area first (ties: smaller y_min, then x_min).
  std::span<const Region> regions(Label color) const;
  // All regions, grouped by colour in increasing label order.
  std::span<const Region> all() const { return regions_; }
  std::span<const Run> runs() const { return {runs_.data(), run_count_}; }

 private:
  // Sums are 64-bit: a 32767^2 frame overflows 32-bit coordinate sums.
  struct RegionStats {
    int64_t sum_x = 0;
    int64_t sum_y = 0;
    int32_t area_px = 0;
    int32_t run_count = 0;
    int16_t x_min = 0;
    int16_t y_min = 0;
    int16_t x_max = 0;
    int16_t y_max = 0;
    Label color = kUnlabeled;
  };

  void reserveFor(size_t pixels);
  int width_ = 0;
  int next_row_ = 0;
  bool include_unlabeled_ = false;
  int32_t prev_row_begin_ = 0;
  void gatherStats();
  void groupAndSort(const RegionOptions& options);

  // Sized for the worst case once; the first run_count_ are this frame's, so
  // runs are written without a capacity check or a branch on each.
  std::vector<Run> runs_;
  size_t run_count_ = 0;
  std::vector<uint16_t> starts_;  // one row's run starts, then the row width
  std::vector<Region> regions_;
  // Run index -> region slot. Only root entries are written or read, so it is
  // never cleared between frames.
  std::vector<int32_t> region_of_root_;
  std::vector<uint32_t> color_begin_;  // per label: first index in regions_, size 257
  std::vector<RegionStats> stats_;     // per region slot, slots in raster order of first run
  std::vector<int32_t> order_;         // surviving slots, grouped by colour and sorted
  size_t reserved_px_ = 0;
};

}  // namespace autochroma::vision
