// Trains a free-space classifier on laser-labelled bird-eye views and scores
// it (seed 001, sections 2.2 and 3.1): the histogram (eqs. 4-5) or the
// Gaussian mixture (eqs. 6-7) on the free pixels, in RGB, normalised RGB
// (eq. 8) or hue-saturation, compiled into a lookup table; precision, recall
// and F (eqs. 9-11) against the laser's labels and, where a simulator gives
// it, against ground truth.
//
// Beyond the paper, each optional: the settings chosen by cross-validation
// over the training views, folds cut along the route (model_selection.hpp):
// Θ, the bins, the components, and even the classifier and its colour space;
// and an explicit obstacle model, which makes the classes (free, obstacle,
// unknown).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/metrics.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/colour_constancy.hpp"
#include "freespace/labelled_view.hpp"
#include "models.pb.h"

namespace autochroma::freespace {

enum class ClassifierKind : uint8_t { kHistogram, kGmm };

base::Expected<ClassifierKind> parseClassifierKind(std::string_view text);
const char* name(ClassifierKind kind);

inline constexpr int kMaxComponents = 16;

struct ModelSelection;  // model_selection.hpp

// A 0 (or a choose_ flag) leaves the setting to cross-validation over the
// training views; any other value is used as it is.
struct TrainerSettings {
  ClassifierKind kind = ClassifierKind::kGmm;
  FeatureSpace space = FeatureSpace::kNormalizedRgb;
  bool choose_kind = false;         // try both classifiers
  bool choose_space = false;        // try RGB, normalised RGB and hue-saturation
  int bins = 12;                    // histogram: per channel, 1..256; 0: chosen
  int components = 1;               // GMM: 1..16; 0: chosen
  int max_components = 8;           // fitClassifier's BIC (components 0 there)
  double theta = 0.0;               // eqs. 5 and 7, in [0, 1]; 0: chosen
  int folds = 7;                    // cross-validation folds, stretches of the route
  bool one_standard_error = false;  // prefer the fewest parameters within one standard error
  bool obstacle_model = false;
  size_t max_samples = 100000;  // training pixels, drawn evenly from the views
  int restarts = 3;
  uint64_t seed = 1;
  // Each view corrected before its pixels are read or classified (colour_constancy.hpp).
  ColourConstancy constancy = ColourConstancy::kNone;
};

struct Scores {
  Confusion laser;  // against the laser's labels (the paper's measure)
  Confusion truth;  // against the simulator's ground truth; empty without it
};

// A bird-eye pixel's YCbCr bytes as the RGB the classifiers see.
Rgb ycbcrPixelToRgb(const uint8_t* ycbcr);

// What `autochroma freespace` does by default, and what the lab's
// "everything chosen" rows and a drive robot's learning use: the classifier,
// the colour space, the bins or K and Θ all chosen by cross-validation.
TrainerSettings everythingChosen(uint64_t seed = 1);

// Whether training `settings` leaves anything to cross-validation.
bool choosesSettings(const TrainerSettings& settings);

// The histogram or mixture of `settings` fitted on free pixels (K = 0: by BIC).
base::Expected<PixelClassifier> fitClassifier(const TrainerSettings& settings,
                                              std::span<const Rgb> free_pixels);

// The training pixels of a set of views: RGB of every pixel with `label`
// where `valid` is set, spread evenly to at most `max` pixels.
std::vector<Rgb> pixelsLabelled(const std::vector<LabelledView>& views, const cv::Mat& valid,
                                uint8_t label, size_t max);

// How well the laser's labels agree with ground truth, where both say something.
Scores labelAgreement(const std::vector<LabelledView>& views);

class FreeSpaceClassifier {
 public:
  FreeSpaceClassifier();
  ~FreeSpaceClassifier();
  FreeSpaceClassifier(FreeSpaceClassifier&&) noexcept;
  FreeSpaceClassifier& operator=(FreeSpaceClassifier&&) noexcept;

  // Fits on the free pixels of `train` and `held_out` together (and their
  // obstacle pixels for the obstacle model). Whatever `settings` leaves to
  // be chosen is chosen first by cross-validation over those views, in
  // stretches of the route: `held_out` is no longer set apart, every view
  // is held out once. Errors name the setting or the fold at fault, and leave
  // the model as it was.
  base::Status train(const std::vector<LabelledView>& train,
                     const std::vector<LabelledView>& held_out, const cv::Mat& valid,
                     const TrainerSettings& settings);
  bool trained() const;

  // kFree, kObstacle (or kUnknown with the obstacle model) per bird-eye pixel;
  // pixels outside `valid` are kUnknown.
  void classify(const cv::Mat& view, const cv::Mat& valid, cv::Mat& classes) const;
  // P(free) of eq. 4 or 6 per pixel (CV_32F), for sweeping the threshold.
  void probability(const cv::Mat& view, cv::Mat& p) const;
  Scores score(const std::vector<LabelledView>& views, const cv::Mat& valid) const;

  double theta() const;
  int components() const;  // GMM: K; histogram: 0
  size_t parameterCount() const;
  size_t trainingPixels() const;
  // The settings in force: every chosen one filled in (the choose_ flags as
  // they were asked).
  const TrainerSettings& settings() const;
  // How they were chosen; nullptr when nothing was (given by hand, or loaded).
  const ModelSelection* selection() const;

  // The model as a camera-only robot loads it.
  models::FreeSpaceModel toMessage() const;
  static base::Expected<FreeSpaceClassifier> fromMessage(const models::FreeSpaceModel& message);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autochroma::freespace
