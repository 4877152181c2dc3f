#include "freespace/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "freespace/classifier/gmm_classifier.hpp"
#include "freespace/classifier/histogram_classifier.hpp"
#include "freespace/classifier/lookup_table.hpp"
#include "freespace/classifier/obstacle_model.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier_message.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_selection.hpp"
#include "hal/ycbcr.hpp"

namespace autochroma::freespace {

Rgb ycbcrPixelToRgb(const uint8_t* ycc) {
  const auto rgb = hal::ycbcrToRgbExact(ycc[0], ycc[1], ycc[2]);
  const auto byte = [](double v) {
    return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  return {byte(rgb[0]), byte(rgb[1]), byte(rgb[2])};
}

base::Expected<PixelClassifier> fitClassifier(const TrainerSettings& s,
                                              std::span<const Rgb> pixels) {
  if (s.kind == ClassifierKind::kHistogram) {
    auto h = HistogramClassifier::train(s.space, s.bins, pixels);
    if (!h) return base::Error{h.error()};
    return PixelClassifier(std::move(h).value());
  }
  EmOptions em;
  em.components = std::max(1, s.components);
  em.restarts = s.restarts;
  em.seed = s.seed;
  auto g = s.components == 0 ? GmmClassifier::trainByBic(s.space, pixels, s.max_components, em)
                             : GmmClassifier::train(s.space, pixels, em);
  if (!g) return base::Error{g.error()};
  return PixelClassifier(std::move(g).value());
}

namespace {

base::Status checkSettings(const TrainerSettings& s) {
  if (!(s.theta >= 0.0 && s.theta <= 1.0))
    return base::Error{"theta: " + std::to_string(s.theta) + " is outside [0, 1] (0: chosen)"};
  // Only the settings the classifier uses: the other may hold anything.
  const bool histogram = s.choose_kind || s.kind == ClassifierKind::kHistogram;
  const bool gmm = s.choose_kind || s.kind == ClassifierKind::kGmm;
  if (histogram && (s.bins < 0 || s.bins > HistogramClassifier::kMaxBinsPerChannel))
    return base::Error{"bins: " + std::to_string(s.bins) + " is outside 1..256 (0: chosen)"};
  if (gmm && (s.components < 0 || s.components > kMaxComponents))
    return base::Error{"components: " + std::to_string(s.components) +
                       " is outside 1..16 (0: chosen)"};
  if (s.folds < 2)
    return base::Error{"folds: " + std::to_string(s.folds) + ", cross-validation needs 2 or more"};
  return base::Ok{};
}

}  // namespace

base::Expected<ClassifierKind> parseClassifierKind(std::string_view text) {
  if (text == "hist") return ClassifierKind::kHistogram;
  if (text == "gmm") return ClassifierKind::kGmm;
  return base::Error{"classifier: '" + std::string(text) + "' is not hist or gmm"};
}

const char* name(ClassifierKind kind) {
  return kind == ClassifierKind::kHistogram ? "hist" : "gmm";
}

std::vector<Rgb> pixelsLabelled(const std::vector<LabelledView>& views, const cv::Mat& valid,
                                uint8_t label, size_t max) {
  size_t total = 0;
  for (const LabelledView& v : views)
    total += static_cast<size_t>(cv::countNonZero((v.labels == label) & (valid != 0)));
  const size_t stride = max == 0 ? 1 : std::max<size_t>(1, (total + max - 1) / max);
  std::vector<Rgb> out;
  out.reserve(total / stride + 1);
  size_t seen = 0;
  for (const LabelledView& v : views) {
    for (int row = 0; row < v.labels.rows; ++row) {
      const uint8_t* l = v.labels.ptr<uint8_t>(row);
      const uint8_t* ok = valid.ptr<uint8_t>(row);
      const uint8_t* px = v.view.ptr<uint8_t>(row);
      for (int col = 0; col < v.labels.cols; ++col) {
        if (l[col] != label || ok[col] == 0) continue;
        if (seen++ % stride == 0) out.push_back(ycbcrPixelToRgb(px + 3 * col));
      }
    }
  }
  return out;
}

Scores labelAgreement(const std::vector<LabelledView>& views) {
  Scores s;
  for (const LabelledView& v : views) {
    if (v.truth.empty()) continue;
    for (int row = 0; row < v.labels.rows; ++row) {
      const uint8_t* l = v.labels.ptr<uint8_t>(row);
      const uint8_t* t = v.truth.ptr<uint8_t>(row);
      for (int col = 0; col < v.labels.cols; ++col)
        if (l[col] != kUnknown && t[col] != kUnknown) s.truth.add(l[col] == kFree, t[col] == kFree);
    }
  }
  return s;
}

TrainerSettings everythingChosen(uint64_t seed) {
  TrainerSettings s;
  s.choose_kind = true;
  s.choose_space = true;
  s.bins = 0;
  s.components = 0;
  s.theta = 0.0;
  s.seed = seed;
  return s;
}

bool choosesSettings(const TrainerSettings& s) {
  return s.choose_kind || s.choose_space || s.theta == 0.0 ||
         (s.kind == ClassifierKind::kHistogram && s.bins == 0) ||
         (s.kind == ClassifierKind::kGmm && s.components == 0);
}

struct FreeSpaceClassifier::Impl {
  TrainerSettings settings;
  std::shared_ptr<const ModelSelection> selection;  // shared: a copy of a trained model keeps it
  std::optional<PixelClassifier> free;
  std::optional<FreeObstacleClassifier> with_obstacle;
  double theta = 0.0;
  size_t training_pixels = 0;
  ProbabilityTable probability;
  FreeSpaceTable table;
  ClassTable classes;

  void compile() {
    probability = compileProbabilityTable(*free);
    table = thresholdTable(probability, Threshold::make(theta).value());
    if (with_obstacle) classes = compileClassTable(*with_obstacle);
  }
};

FreeSpaceClassifier::FreeSpaceClassifier() : impl_(std::make_unique<Impl>()) {}
FreeSpaceClassifier::~FreeSpaceClassifier() = default;
FreeSpaceClassifier::FreeSpaceClassifier(FreeSpaceClassifier&&) noexcept = default;
FreeSpaceClassifier& FreeSpaceClassifier::operator=(FreeSpaceClassifier&&) noexcept = default;

base::Status FreeSpaceClassifier::train(const std::vector<LabelledView>& train,
                                        const std::vector<LabelledView>& held_out,
                                        const cv::Mat& valid, const TrainerSettings& settings) {
  if (auto ok = checkSettings(settings); !ok) return ok;
  if (settings.constancy != ColourConstancy::kNone) {
    // Colour constancy: train as usual on the corrected views.
    const auto corrected = [&](const std::vector<LabelledView>& views) {
      std::vector<LabelledView> out = views;
      for (LabelledView& v : out) {
        cv::Mat storage;
        v.view = correctedView(settings.constancy, v.view, valid, storage);
      }
      return out;
    };
    TrainerSettings plain = settings;
    plain.constancy = ColourConstancy::kNone;
    base::Status status = this->train(corrected(train), corrected(held_out), valid, plain);
    if (status) impl_->settings.constancy = settings.constancy;
    return status;
  }
  std::vector<LabelledView> all = train;
  all.insert(all.end(), held_out.begin(), held_out.end());
  Impl next;
  next.settings = settings;
  if (choosesSettings(settings)) {
    auto selection = selectModel(all, valid, settings);
    if (!selection) return base::Error{"choosing the settings: " + selection.error()};
    const SelectionRow& chosen = selection.value().chosen;
    next.settings.kind = chosen.kind;
    next.settings.space = chosen.space;
    (chosen.kind == ClassifierKind::kHistogram ? next.settings.bins : next.settings.components) =
        chosen.n;
    next.settings.theta = chosen.theta;
    next.selection = std::make_shared<const ModelSelection>(std::move(selection).value());
  }
  const TrainerSettings& s = next.settings;
  next.theta = s.theta;
  const std::vector<Rgb> pixels = pixelsLabelled(all, valid, kFree, s.max_samples);
  auto model = fitClassifier(s, pixels);
  if (!model) return base::Error{"training: " + model.error()};
  next.training_pixels = pixels.size();
  next.free = std::move(model).value();
  if (s.obstacle_model) {
    const std::vector<Rgb> obstacle = pixelsLabelled(all, valid, kObstacle, s.max_samples);
    auto o = fitClassifier(s, obstacle);
    if (!o) return base::Error{"training the obstacle model: " + o.error()};
    auto both = FreeObstacleClassifier::make(*next.free, std::move(o).value(),
                                             Threshold::make(next.theta).value());
    if (!both) return base::Error{"obstacle model: " + both.error()};
    next.with_obstacle = std::move(both).value();
  }
  next.compile();
  *impl_ = std::move(next);
  return base::Ok{};
}

bool FreeSpaceClassifier::trained() const {
  return impl_->free.has_value();
}

void FreeSpaceClassifier::classify(const cv::Mat& raw_view, const cv::Mat& valid,
                                   cv::Mat& classes) const {
  cv::Mat storage;  // colour constancy: the view as the model was trained on such views
  const cv::Mat& view = correctedView(impl_->settings.constancy, raw_view, valid, storage);
  classes.create(view.rows, view.cols, CV_8UC1);
  if (!trained()) {  // nothing learnt: nothing is known
    classes.setTo(kUnknown);
    return;
  }
  const std::span<uint8_t> out(classes.ptr<uint8_t>(), classes.total());
  const auto ok =
      impl_->with_obstacle
          ? classifyImage(impl_->classes, view.ptr<uint8_t>(), view.cols, view.rows, view.step, out)
          : classifyImage(impl_->table, view.ptr<uint8_t>(), view.cols, view.rows, view.step, out);
  (void)ok;  // sizes match by construction
  if (!impl_->with_obstacle) {
    // The binary table says free or not; not free is an obstacle.
    for (uint8_t& c : out)
      c = c == kTableFree ? kFree : kObstacle;
  }
  classes.setTo(kUnknown, valid == 0);
}

void FreeSpaceClassifier::probability(const cv::Mat& raw_view, cv::Mat& p) const {
  cv::Mat storage;  // colour constancy, estimated over the whole view (there is no mask here)
  const cv::Mat& view = correctedView(impl_->settings.constancy, raw_view, cv::Mat(), storage);
  p.create(view.rows, view.cols, CV_32FC1);
  if (!trained()) {
    p.setTo(0.0F);
    return;
  }
  for (int row = 0; row < view.rows; ++row) {
    const uint8_t* px = view.ptr<uint8_t>(row);
    float* out = p.ptr<float>(row);
    for (int col = 0; col < view.cols; ++col, px += 3)
      out[col] = impl_->probability.at(px[0], px[1], px[2]);
  }
}

Scores FreeSpaceClassifier::score(const std::vector<LabelledView>& views,
                                  const cv::Mat& valid) const {
  Scores s;
  cv::Mat classes;
  for (const LabelledView& v : views) {
    classify(v.view, valid, classes);
    for (int row = 0; row < classes.rows; ++row) {
      const uint8_t* c = classes.ptr<uint8_t>(row);
      const uint8_t* l = v.labels.ptr<uint8_t>(row);
      const uint8_t* t = v.truth.empty() ? nullptr : v.truth.ptr<uint8_t>(row);
      for (int col = 0; col < classes.cols; ++col) {
        if (c[col] == kUnknown && valid.at<uint8_t>(row, col) == 0) continue;
        const bool predicted_free = c[col] == kFree;
        if (l[col] != kUnknown) s.laser.add(predicted_free, l[col] == kFree);
        if (t != nullptr && t[col] != kUnknown) s.truth.add(predicted_free, t[col] == kFree);
      }
    }
  }
  return s;
}

double FreeSpaceClassifier::theta() const {
  return impl_->theta;
}
int FreeSpaceClassifier::components() const {
  if (!impl_->free) return 0;
  const auto* g = std::get_if<GmmClassifier>(&*impl_->free);
  return g != nullptr ? g->mixture().components() : 0;
}
size_t FreeSpaceClassifier::parameterCount() const {
  return impl_->free ? freespace::parameterCount(*impl_->free) : 0;
}
size_t FreeSpaceClassifier::trainingPixels() const {
  return impl_->training_pixels;
}
const TrainerSettings& FreeSpaceClassifier::settings() const {
  return impl_->settings;
}
const ModelSelection* FreeSpaceClassifier::selection() const {
  return impl_->selection.get();
}

models::FreeSpaceModel FreeSpaceClassifier::toMessage() const {
  models::FreeSpaceModel m;
  if (!impl_->free) return m;
  *m.mutable_free() = classifierMessage(*impl_->free);
  m.set_theta(impl_->theta);
  if (impl_->with_obstacle) {
    *m.mutable_obstacle() = classifierMessage(impl_->with_obstacle->obstacleModel());
  }
  m.set_training_pixels(impl_->training_pixels);
  m.set_constancy(constancyMessage(impl_->settings.constancy));
  return m;
}

base::Expected<FreeSpaceClassifier> FreeSpaceClassifier::fromMessage(
    const models::FreeSpaceModel& message) {
  auto free = classifierOf(message.free(), "free");
  if (!free) return base::Error{free.error()};
  auto theta = Threshold::make(message.theta(), "theta");
  if (!theta) return base::Error{theta.error()};
  auto constancy = constancyOf(message.constancy());
  if (!constancy) return base::Error{constancy.error()};
  FreeSpaceClassifier out;
  out.impl_->settings.constancy = constancy.value();
  Impl& impl = *out.impl_;
  impl.theta = message.theta();
  impl.training_pixels = message.training_pixels();
  impl.settings.kind = message.free().kind() == models::FreeSpaceModel::HISTOGRAM
                           ? ClassifierKind::kHistogram
                           : ClassifierKind::kGmm;
  impl.settings.space = freespace::space(free.value());
  impl.settings.theta = message.theta();
  if (const auto* h = std::get_if<HistogramClassifier>(&free.value()))
    impl.settings.bins = h->binsPerChannel();
  if (const auto* g = std::get_if<GmmClassifier>(&free.value()))
    impl.settings.components = g->mixture().components();
  impl.free = std::move(free).value();
  if (message.has_obstacle()) {
    auto obstacle = classifierOf(message.obstacle(), "obstacle");
    if (!obstacle) return base::Error{obstacle.error()};
    auto both =
        FreeObstacleClassifier::make(*impl.free, std::move(obstacle).value(), theta.value());
    if (!both) return base::Error{"obstacle: " + both.error()};
    impl.with_obstacle = std::move(both).value();
    impl.settings.obstacle_model = true;
  }
  impl.compile();
  return out;
}

}  // namespace autochroma::freespace
