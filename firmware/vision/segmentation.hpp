// Segmentation: a YCbCr frame becomes a label image by one colour-map load per
// pixel. This is the only per-pixel colour work on the robot.
#pragma once

#include <span>

#include "hal/frame.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::vision {

// Resizes `out` to the frame (reusing its buffer) and fills it.
void segment(const hal::FrameView& frame, const ColorMap& map, LabelImage& out);

// segment() and RegionExtractor::extract() in one pass: each row is segmented
// and run-length encoded while its labels are still in L1. Same results.
void segmentAndExtract(const hal::FrameView& frame, const ColorMap& map, LabelImage& labels,
                       RegionExtractor& regions, const RegionOptions& options = {});

// The same result computed without the table: eq. 3 evaluated at every pixel
// from the models. The test oracle and the benchmark baseline for segment().
void segmentByModels(const hal::FrameView& frame, std::span<const ColorModel> models,
                     const Quantizer& quantizer, const ColorMapParams& params, LabelImage& out);

}  // namespace autochroma::vision
