#include "app/sim/freespace_constancy_trial.hpp"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "app/sim/freespace_pictures.hpp"
#include "app/sim/freespace_sweep.hpp"
#include "app/sim/plot_canvas.hpp"
#include "app/sim/sim_freespace_run.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold_sweep.hpp"
#include "freespace/laser_labeler.hpp"
#include "vision/picture_labels.hpp"

namespace autochroma::app {
namespace {

using freespace::ClassifierKind;
using freespace::ColourConstancy;
using freespace::FeatureSpace;
using freespace::LabelledView;

// The training pixels the oracle's fits see, as `experiment freespace` does.
constexpr size_t kTrainingPixels = 100000;

std::vector<LabelledView> corrected(const std::vector<LabelledView>& views, const cv::Mat& valid,
                                    ColourConstancy constancy) {
  std::vector<LabelledView> out = views;
  for (LabelledView& v : out) {
    cv::Mat storage;
    v.view = freespace::correctedView(constancy, v.view, valid, storage);
  }
  return out;
}

// The test views' pixels (every other row and column) with both verdicts.
struct TestPixels {
  std::vector<freespace::Rgb> pixels;
  std::vector<uint8_t> laser_free, laser_skip, truth_free, truth_skip;
};

TestPixels testPixelsOf(const std::vector<LabelledView>& views, const cv::Mat& valid) {
  TestPixels out;
  for (const LabelledView& v : views) {
    for (int row = 0; row < v.labels.rows; row += 2) {
      const uint8_t* l = v.labels.ptr<uint8_t>(row);
      const uint8_t* t = v.truth.empty() ? nullptr : v.truth.ptr<uint8_t>(row);
      const uint8_t* ok = valid.ptr<uint8_t>(row);
      const uint8_t* px = v.view.ptr<uint8_t>(row);
      for (int col = 0; col < v.labels.cols; col += 2) {
        const uint8_t truth = t != nullptr ? t[col] : freespace::kUnknown;
        if (ok[col] == 0 || (l[col] == freespace::kUnknown && truth == freespace::kUnknown))
          continue;
        out.pixels.push_back(freespace::ycbcrPixelToRgb(px + 3 * col));
        out.laser_free.push_back(l[col] == freespace::kFree ? 1 : 0);
        out.laser_skip.push_back(l[col] == freespace::kUnknown ? 1 : 0);
        out.truth_free.push_back(truth == freespace::kFree ? 1 : 0);
        out.truth_skip.push_back(truth == freespace::kUnknown ? 1 : 0);
      }
    }
  }
  return out;
}

freespace::TrainerSettings trainerSettings(const ConstancySetting& s, uint64_t seed) {
  freespace::TrainerSettings t;
  t.bins = 0;  // n and Θ chosen by cross-validation, as `autochroma freespace` does
  t.components = 0;
  t.theta = 0.0;
  t.kind = s.kind;
  t.space = s.choice.space;
  t.constancy = s.choice.constancy;
  t.seed = seed;
  return t;
}

base::Status oracleGrid(const ConstancySetting& s, std::span<const freespace::Rgb> train_free,
                        const TestPixels& test, uint64_t seed, SettingResult& r) {
  r.ns = sweepNs(s.kind);
  r.thetas = sweepThetas();
  std::vector<float> probability(test.pixels.size());
  for (int n : r.ns) {
    freespace::TrainerSettings t = trainerSettings(s, seed);
    t.bins = n;
    t.components = n;
    auto classifier = freespace::fitClassifier(t, train_free);
    if (!classifier)
      return base::Error{s.name() + " n=" + std::to_string(n) + ": " + classifier.error()};
    for (size_t i = 0; i < test.pixels.size(); ++i)
      probability[i] =
          static_cast<float>(freespace::probability(classifier.value(), test.pixels[i]));
    auto laser =
        freespace::sweepThresholds(probability, test.laser_free, test.laser_skip, r.thetas);
    auto truth =
        freespace::sweepThresholds(probability, test.truth_free, test.truth_skip, r.thetas);
    if (!laser || !truth) return base::Error{!laser ? laser.error() : truth.error()};
    std::vector<double> fl, ft;
    for (size_t j = 0; j < r.thetas.size(); ++j) {
      fl.push_back(laser.value()[j].f());
      ft.push_back(truth.value()[j].f());
    }
    r.f_laser.push_back(std::move(fl));
    r.f_truth.push_back(std::move(ft));
  }
  return base::Ok{};
}

// What the oracle sees of one constancy's views: the free pixels of all 14
// training views, and the test views' pixels.
struct OraclePixels {
  std::vector<freespace::Rgb> train_free;
  TestPixels test;
};

OraclePixels oraclePixels(const FreeSpaceRun& run, ColourConstancy constancy) {
  std::vector<LabelledView> train = corrected(run.train, run.valid, constancy);
  const std::vector<LabelledView> held_out = corrected(run.held_out, run.valid, constancy);
  train.insert(train.end(), held_out.begin(), held_out.end());
  return {freespace::pixelsLabelled(train, run.valid, freespace::kFree, kTrainingPixels),
          testPixelsOf(corrected(run.test, run.valid, constancy), run.valid)};
}

// The picture's classifiers: GMM in nRGB, gray-world and white-patch.
struct PictureModels {
  const freespace::FreeSpaceClassifier* nrgb = nullptr;
  const freespace::FreeSpaceClassifier* grayworld = nullptr;
  const freespace::FreeSpaceClassifier* whitepatch = nullptr;
};

cv::Mat tile(const vision::RgbImage& image, const std::string& caption) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat half;
  cv::resize(rgb, half, cv::Size(image.width / 2, image.height / 2), 0, 0, cv::INTER_AREA);
  cv::rectangle(half, cv::Rect(0, 0, half.cols, 16), cv::Scalar(255, 255, 255), cv::FILLED);
  plotText(half, caption, 3, 12);
  return half;
}

double viewF(const freespace::FreeSpaceClassifier& c, const LabelledView& v, const cv::Mat& valid) {
  return c.score({v}, valid).truth.f();
}

vision::RgbImage picture(const FreeSpaceRun& run, const PictureModels& m) {
  const LabelledView& train = run.train[run.train.size() / 2];
  const LabelledView& test = run.test[run.test.size() / 2];
  cv::Mat gw, wp;
  const cv::Mat& valid = run.valid;
  const auto classified = [&](const freespace::FreeSpaceClassifier& c, const char* what) {
    cv::Mat classes;
    c.classify(test.view, valid, classes);
    char caption[96];
    std::snprintf(caption, sizeof caption, "%s: F %.3f vs truth", what, viewF(c, test, valid));
    return tile(overlayRgb(test.view, classes), caption);
  };
  const std::vector<cv::Mat> top = {
      tile(birdEyeRgb(train.view), "training view, old light"),
      tile(birdEyeRgb(test.view), "test view, new light"),
      tile(birdEyeRgb(freespace::correctedView(ColourConstancy::kGrayWorld, test.view, valid, gw)),
           "test view, gray-world corrected"),
      tile(birdEyeRgb(freespace::correctedView(ColourConstancy::kWhitePatch, test.view, valid, wp)),
           "test view, white-patch corrected")};
  const std::vector<cv::Mat> bottom = {
      tile(labelsRgb(test.truth, valid), "truth (white: free)"), classified(*m.nrgb, "GMM nRGB"),
      classified(*m.grayworld, "GMM gray-world"), classified(*m.whitepatch, "GMM white-patch")};
  cv::Mat a, b, both;
  cv::hconcat(top, a);
  cv::hconcat(bottom, b);
  cv::vconcat(a, b, both);
  vision::PictureLabels labels;
  labels.title = "Free space under a change of light (" + run.world + ")";
  labels.legend = {{{{255, 255, 255}}, "truth: free"},
                   {{{0, 0, 0}}, "truth: obstacle"},
                   {{{128, 128, 128}}, "truth: unknown"},
                   {{{230, 200, 0}}, "the robot's own pixels"},
                   {{{60, 200, 60}}, "classified free (green tint)"},
                   {{{200, 60, 60}}, "classified obstacle (red tint)"}};
  labels.notes = {"top: the views; bottom: truth and each GMM's verdict on the new-light view"};
  labels.frame = false;
  return vision::labelled(toRgbImage(both), labels);
}

WorldResult evaluate(const FreeSpaceRun& run, uint64_t seed, std::optional<vision::RgbImage>* out) {
  WorldResult w;
  w.label_f = run.label_quality.truth.f();
  // Indexed by ColourConstancy: none, gray world, white patch.
  std::vector<OraclePixels> pixels;
  for (ColourConstancy c :
       {ColourConstancy::kNone, ColourConstancy::kGrayWorld, ColourConstancy::kWhitePatch})
    pixels.push_back(oraclePixels(run, c));
  std::vector<freespace::FreeSpaceClassifier> kept(3);
  PictureModels models{&kept[0], &kept[1], &kept[2]};
  for (const ConstancySetting& s : constancySettings()) {
    SettingResult r;
    const auto c = static_cast<size_t>(s.choice.constancy);
    freespace::FreeSpaceClassifier classifier;
    // Automatic: the raw views through the trainer, which corrects them itself.
    if (auto st = classifier.train(run.train, run.held_out, run.valid, trainerSettings(s, seed));
        !st) {
      r.error = s.name() + ": " + st.error();
      w.settings.push_back(r);
      continue;
    }
    const freespace::Scores scores = classifier.score(run.test, run.valid);
    r.auto_f_laser = scores.laser.f();
    r.auto_f_truth = scores.truth.f();
    r.auto_theta = classifier.theta();
    // Oracle: the corrected views' pixels, every n and Θ on the test views.
    if (auto st = oracleGrid(s, pixels[c].train_free, pixels[c].test, seed, r); !st) {
      r.error = st.error();
      w.settings.push_back(r);
      continue;
    }
    r.ok = true;
    w.settings.push_back(r);
    // The picture's: GMM nRGB, and GMM in RGB after each correction.
    const bool none = s.choice.constancy == ColourConstancy::kNone;
    const FeatureSpace pictured = none ? FeatureSpace::kNormalizedRgb : FeatureSpace::kRgb;
    if (out != nullptr && s.kind == ClassifierKind::kGmm && s.choice.space == pictured)
      kept[c] = std::move(classifier);
  }
  w.ok = true;
  for (const SettingResult& r : w.settings) {
    if (!r.ok) {
      w.ok = false;
      w.error = r.error;
      break;
    }
  }
  if (out != nullptr && w.ok && !run.train.empty() && !run.test.empty())
    *out = picture(run, models);
  return w;
}

bool sameView(const LabelledView& a, const LabelledView& b) {
  return a.view.size() == b.view.size() && cv::norm(a.view, b.view, cv::NORM_INF) == 0.0;
}

}  // namespace

std::string ConstancySetting::name() const {
  return std::string(freespace::name(kind)) + " " + freespace::spaceChoiceName(choice);
}

std::vector<ConstancySetting> constancySettings() {
  const freespace::SpaceChoice choices[] = {
      {ColourConstancy::kNone, FeatureSpace::kRgb},
      {ColourConstancy::kNone, FeatureSpace::kNormalizedRgb},
      {ColourConstancy::kNone, FeatureSpace::kHueSaturation},
      {ColourConstancy::kGrayWorld, FeatureSpace::kRgb},
      {ColourConstancy::kWhitePatch, FeatureSpace::kRgb},
      {ColourConstancy::kGrayWorld, FeatureSpace::kNormalizedRgb},
      {ColourConstancy::kWhitePatch, FeatureSpace::kNormalizedRgb},
  };
  std::vector<ConstancySetting> out;
  for (ClassifierKind k : {ClassifierKind::kGmm, ClassifierKind::kHistogram})
    for (const freespace::SpaceChoice& c : choices)
      out.push_back({k, c});
  return out;
}

ConstancyTrial runConstancyTrial(const world::World& changed, const world::World& control,
                                 uint64_t seed, bool want_picture) {
  ConstancyTrial t;
  t.seed = seed;
  FreeSpaceRunOptions options;
  options.seed = seed;
  options.max_attempts = 1;  // the views are what counts here, not the run's own model
  std::optional<FreeSpaceRun> runs[2];
  WorldResult* results[2] = {&t.changed, &t.control};
  const world::World* worlds[2] = {&changed, &control};
  for (int i = 0; i < 2; ++i) {
    auto run = runFreeSpace(*worlds[i], options);
    if (!run || run.value().train.empty() || run.value().test.empty()) {
      results[i]->error =
          worlds[i]->name() + ": " + (run ? "no views: " + run.value().error : run.error());
      return t;
    }
    runs[i] = std::move(run).value();
  }
  const FreeSpaceRun& a = *runs[0];
  const FreeSpaceRun& b = *runs[1];
  std::vector<LabelledView> train_a = a.train, train_b = b.train;
  train_a.insert(train_a.end(), a.held_out.begin(), a.held_out.end());
  train_b.insert(train_b.end(), b.held_out.begin(), b.held_out.end());
  t.train_total = static_cast<int>(train_a.size());
  for (size_t i = 0; i < train_a.size() && i < train_b.size(); ++i)
    t.train_same += sameView(train_a[i], train_b[i]) ? 1 : 0;
  t.test_total = static_cast<int>(a.test.size());
  for (size_t i = 0; i < a.test.size(); ++i)
    t.test_changed += i < b.test.size() && sameView(a.test[i], b.test[i]) ? 0 : 1;
  t.changed = evaluate(a, seed, want_picture ? &t.picture : nullptr);
  t.control = evaluate(b, seed, nullptr);
  return t;
}

}  // namespace autochroma::app
