// A segmented frame: one colour label per pixel, row-major, packed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "vision/color_map.hpp"

namespace autochroma::vision {

class LabelImage {
 public:
  LabelImage() = default;
  LabelImage(int width, int height) { resize(width, height); }

  // Keeps the buffer when the size does not grow: no allocation per frame.
  void resize(int width, int height) {
    width_ = width;
    height_ = height;
    labels_.resize(static_cast<size_t>(width) * static_cast<size_t>(height));
  }

  int width() const { return width_; }
  int height() const { return height_; }
  Label at(int x, int y) const { return labels_[index(x, y)]; }
  Label& at(int x, int y) { return labels_[index(x, y)]; }
  const Label* row(int y) const { return labels_.data() + index(0, y); }
  Label* row(int y) { return labels_.data() + index(0, y); }
  const std::vector<Label>& data() const { return labels_; }
  std::vector<Label>& data() { return labels_; }

 private:
  size_t index(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x);
  }

  int width_ = 0;
  int height_ = 0;
  std::vector<Label> labels_;
};

}  // namespace autochroma::vision
