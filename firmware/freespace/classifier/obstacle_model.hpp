// The paper's proposed extension (section 5): learn the obstacles' colours too,
// and label a pixel (free space, obstacle, unknown) instead of (free space,
// non-free space).
//
// Decision rule, with p_f and p_o the free and obstacle models' probabilities
// of the pixel's colour (both masses of the same cells, see make()):
//   unknown   if p_f < floor and p_o < floor  (neither model has seen it);
//   free      if p_f > p_o;
//   obstacle  otherwise.
// That is maximum likelihood between the two classes with equal priors, plus a
// rejection option. Ties go to obstacle: for a robot, calling a wall free is
// the expensive mistake. The floor plays Θ's role for unknown colours, and no
// per-class threshold is needed, which is the paper's hope for "automating the
// selection of thresholds".
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/lookup_table.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold.hpp"
#include "hal/frame.hpp"

namespace autochroma::freespace {

// The same byte values as the laser's labels (freespace/laser_labeler.hpp).
enum class PixelClass : uint8_t { kObstacle = 0, kFree = 1, kUnknown = 255 };

class FreeObstacleClassifier {
 public:
  // The two models must be of one kind and one colour space, and histograms
  // must have the same bins, so that p_f and p_o are masses of the same cells
  // and comparable. Errors name the model that does not match.
  static base::Expected<FreeObstacleClassifier> make(PixelClassifier free_model,
                                                     PixelClassifier obstacle_model,
                                                     Threshold unknown_floor);

  const PixelClassifier& freeModel() const { return free_; }
  const PixelClassifier& obstacleModel() const { return obstacle_; }
  Threshold unknownFloor() const { return floor_; }

  PixelClass classify(Rgb rgb) const;

 private:
  FreeObstacleClassifier(PixelClassifier free_model, PixelClassifier obstacle_model,
                         Threshold floor);

  PixelClassifier free_;
  PixelClassifier obstacle_;
  Threshold floor_;
};

// The decision rule alone, for callers holding the two probabilities.
PixelClass decideClass(double p_free, double p_obstacle, double unknown_floor);

// A PixelClass per YCbCr cell (lookup_table.hpp for the indexing).
struct ClassTable {
  std::vector<uint8_t> cells;  // kLutCells PixelClass values
  PixelClass at(uint8_t y, uint8_t cb, uint8_t cr) const {
    return static_cast<PixelClass>(cells[lutIndex(y, cb, cr)]);
  }
};

ClassTable compileClassTable(const FreeObstacleClassifier& classifier);

// PixelClass bytes per pixel, packed width x height (lookupImage's errors).
base::Status classifyImage(const ClassTable& table, const uint8_t* ycbcr, int width, int height,
                           size_t stride_bytes, std::span<uint8_t> classes);
base::Status classifyImage(const ClassTable& table, const hal::FrameView& frame,
                           std::span<uint8_t> classes);

}  // namespace autochroma::freespace
