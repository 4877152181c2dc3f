// Seed 001's parameter study on one run's views (section 2.3.2): for each
// classifier and colour space, the model fitted on the 14 training views at
// each number of bins or components, and F (eq. 11) on the 14 test views at
// each threshold Θ on a log scale. The Θ sweep is one pass over the sorted
// probabilities, so a whole grid costs one fit per n.
#pragma once

#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "freespace/classifier/threshold_choice.hpp"
#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"

namespace autochroma::app {

struct SweepSetting {
  freespace::ClassifierKind kind;
  freespace::FeatureSpace space;
};

// The grid of one setting on one run: f[i][j] at n = ns[i], Θ = thetas[j].
struct SweepGrid {
  SweepSetting setting;
  std::vector<int> ns;
  std::vector<double> thetas;
  std::vector<std::vector<double>> f;
  std::vector<size_t> parameters;  // per n
};

// The settings the paper compares (both classifiers in RGB and normalised
// RGB) and hue-saturation beside them.
std::vector<SweepSetting> sweepSettings();
std::vector<int> sweepNs(freespace::ClassifierKind kind);
std::vector<double> sweepThetas();

// The labelled test pixels of `views` (every `stride`-th row and column: F
// barely moves, the sweeps get cheaper), and the free training pixels.
freespace::LabelledPixels testPixels(const std::vector<freespace::LabelledView>& views,
                                     const cv::Mat& valid, int stride = 2);

// Fits at every n and scores every Θ. The sweep evaluates each classifier on
// the pixels directly rather than through its lookup table, which would cost
// 2M cells per fit; the table agrees with it on >= 99 % of colours
// (tests/freespace_classifier/lookup_table_test.cpp).
base::Expected<SweepGrid> sweep(const SweepSetting& setting,
                                std::span<const freespace::Rgb> train_free,
                                const freespace::LabelledPixels& test, uint64_t seed);

}  // namespace autochroma::app
