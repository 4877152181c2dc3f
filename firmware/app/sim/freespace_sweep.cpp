#include "app/sim/freespace_sweep.hpp"

#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold_sweep.hpp"
#include "freespace/laser_labeler.hpp"

namespace autochroma::app {

std::vector<SweepSetting> sweepSettings() {
  using freespace::ClassifierKind;
  using freespace::FeatureSpace;
  std::vector<SweepSetting> out;
  for (ClassifierKind k : {ClassifierKind::kGmm, ClassifierKind::kHistogram})
    for (FeatureSpace s :
         {FeatureSpace::kRgb, FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation})
      out.push_back({k, s});
  return out;
}

std::vector<int> sweepNs(freespace::ClassifierKind kind) {
  if (kind == freespace::ClassifierKind::kGmm) return {1, 2, 3, 4, 5, 6, 7, 8};
  return {2, 3, 4, 5, 7, 9, 12, 16, 22, 30, 40, 56, 80};
}

std::vector<double> sweepThetas() {
  return freespace::logSpace(1e-8, 1.0, 81).value();
}

freespace::LabelledPixels testPixels(const std::vector<freespace::LabelledView>& views,
                                     const cv::Mat& valid, int stride) {
  freespace::LabelledPixels out;
  for (const freespace::LabelledView& v : views) {
    for (int row = 0; row < v.labels.rows; row += stride) {
      const uint8_t* l = v.labels.ptr<uint8_t>(row);
      const uint8_t* ok = valid.ptr<uint8_t>(row);
      const uint8_t* px = v.view.ptr<uint8_t>(row);
      for (int col = 0; col < v.labels.cols; col += stride) {
        if (ok[col] == 0 || l[col] == freespace::kUnknown) continue;
        out.pixels.push_back(freespace::ycbcrPixelToRgb(px + 3 * col));
        out.free.push_back(l[col] == freespace::kFree ? 1 : 0);
      }
    }
  }
  return out;
}

base::Expected<SweepGrid> sweep(const SweepSetting& setting,
                                std::span<const freespace::Rgb> train_free,
                                const freespace::LabelledPixels& test, uint64_t seed) {
  SweepGrid grid;
  grid.setting = setting;
  grid.ns = sweepNs(setting.kind);
  grid.thetas = sweepThetas();
  std::vector<float> probability(test.pixels.size());
  for (int n : grid.ns) {
    freespace::TrainerSettings s;
    s.kind = setting.kind;
    s.space = setting.space;
    s.bins = n;
    s.components = n;
    s.seed = seed;
    auto classifier = freespace::fitClassifier(s, train_free);
    if (!classifier)
      return base::Error{std::string(freespace::name(setting.kind)) + " n=" + std::to_string(n) +
                         ": " + classifier.error()};
    for (size_t i = 0; i < test.pixels.size(); ++i)
      probability[i] =
          static_cast<float>(freespace::probability(classifier.value(), test.pixels[i]));
    auto points = freespace::sweepThresholds(probability, test.free, {}, grid.thetas);
    if (!points) return base::Error{points.error()};
    std::vector<double> f;
    for (const auto& point : points.value())
      f.push_back(point.f());
    grid.f.push_back(std::move(f));
    grid.parameters.push_back(freespace::parameterCount(classifier.value()));
  }
  return grid;
}

}  // namespace autochroma::app
