// How well a learnt colour map does, judged against the simulator's ground
// truth: segmentation accuracy over fixed test views (seed 000: ~15 images,
// objects of interest below the horizon), and the "hand-labelled" baseline
// map built from ground-truth labels.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "hal/pose.hpp"
#include "sim/renderer.hpp"
#include "vision/color_map.hpp"
#include "world.pb.h"

namespace autochroma::app {

// The world's test_views, or, when it lists none, one view of each candidate
// object from 1.2 m on the side of the field centre: at least 15 in all.
std::vector<hal::Pose2D> testViews(const world::World& world);
// The world's test_points, or five spread over the field.
std::vector<hal::Pose2D> testPoints(const world::World& world);

struct AccuracyResult {
  double accuracy = 0.0;  // correct / scored, over all views together
  double mean = 0.0;      // of the per-view accuracies
  double sd = 0.0;
  int64_t scored = 0;
  int64_t correct = 0;
  std::vector<double> per_view;
  // confusion[truth][label]: scored pixels of each true colour by the label
  // the map gave them; the last column is "unlabelled".
  std::vector<std::vector<int64_t>> confusion;
  // Of the pixels whose truth is `color`, the share labelled right (recall).
  double recall(int color) const;
  int64_t truthPixels(int color) const;
};

// Renders each view (with sensor noise from `seed`), segments it with `map`
// and counts the scored pixels (labelled, below the horizon) it labels right.
AccuracyResult segmentationAccuracy(const vision::ColorMap& map, sim::Renderer& renderer,
                                    const std::vector<hal::Pose2D>& views, double lens_height_m,
                                    uint64_t seed);

// The same for several maps over one rendering of each view: what maps
// compared under the same light (and the same sensor noise) are scored with.
std::vector<AccuracyResult> segmentationAccuracies(std::span<const vision::ColorMap* const> maps,
                                                   sim::Renderer& renderer,
                                                   const std::vector<hal::Pose2D>& views,
                                                   double lens_height_m, uint64_t seed);

// segmentationAccuracy over the test views of `lit_by`, rendered as it lights
// and images them: a map learnt in one world scored under another's light or
// camera (the views and the ground truth depend on geometry alone). A world
// the simulator cannot build is an error.
base::Expected<AccuracyResult> testViewAccuracy(const vision::ColorMap& map,
                                                const world::World& lit_by, uint64_t seed);

// The baseline the paper compares with, a map from hand-labelled images: a
// smoothed histogram of each colour's ground-truth pixels over 32 training
// views (not the test views), turned into a map by eq. 3.
std::unique_ptr<vision::ColorMap> groundTruthMap(const world::World& world, sim::Renderer& renderer,
                                                 uint64_t seed);

}  // namespace autochroma::app
