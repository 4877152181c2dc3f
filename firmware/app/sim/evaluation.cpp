#include "app/sim/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vision/histogram_model.hpp"
#include "vision/label_image.hpp"
#include "vision/segmentation.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

hal::Pose2D toPose(const world::Pose2& p) {
  return {p.x_m(), p.y_m(), p.theta_deg() * kDeg};
}

}  // namespace

std::vector<hal::Pose2D> testViews(const world::World& world) {
  std::vector<hal::Pose2D> views;
  for (const world::Pose2& p : world.test_views())
    views.push_back(toPose(p));
  if (!views.empty()) return views;
  const world::Field& f = world.field();
  const double cx = 0.5 * (f.x_min_m() + f.x_max_m());
  const double cy = 0.5 * (f.y_min_m() + f.y_max_m());
  for (const world::Object& o : world.objects()) {
    if (o.not_a_candidate() || o.geometry() == world::PLANE) continue;
    double dx = cx - o.position().x_m();
    double dy = cy - o.position().y_m();
    const double len = std::max(std::hypot(dx, dy), 1e-6);
    const double x = std::clamp(o.position().x_m() + dx / len * 1.2, f.x_min_m(), f.x_max_m());
    const double y = std::clamp(o.position().y_m() + dy / len * 1.2, f.y_min_m(), f.y_max_m());
    views.push_back({x, y, std::atan2(o.position().y_m() - y, o.position().x_m() - x)});
  }
  // Fill up to 16 with views from a ring around the centre, looking outward.
  for (int k = 0; views.size() < 16; ++k) {
    const double a = k * 2 * std::numbers::pi / 8 + 0.3;
    views.push_back({cx + 0.3 * (f.x_max_m() - cx) * std::cos(a),
                     cy + 0.3 * (f.y_max_m() - cy) * std::sin(a), a});
  }
  return views;
}

std::vector<hal::Pose2D> testPoints(const world::World& world) {
  return planning::testPoints(world);
}

int64_t AccuracyResult::truthPixels(int color) const {
  int64_t n = 0;
  for (int64_t v : confusion[static_cast<size_t>(color)])
    n += v;
  return n;
}

double AccuracyResult::recall(int color) const {
  const int64_t n = truthPixels(color);
  return n > 0 ? static_cast<double>(
                     confusion[static_cast<size_t>(color)][static_cast<size_t>(color)]) /
                     static_cast<double>(n)
               : 0.0;
}

namespace {

// One view's scored pixels, as `map` labels them, into `r`.
void scoreView(const sim::RenderedView& view, const vision::ColorMap& map,
               vision::LabelImage& labels, AccuracyResult& r) {
  const auto colors = static_cast<size_t>(map.colorCount());
  vision::segment(view.frame.view(), map, labels);
  int64_t scored = 0;
  int64_t correct = 0;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const size_t i =
          static_cast<size_t>(y) * static_cast<size_t>(labels.width()) + static_cast<size_t>(x);
      if (view.scored[i] == 0) continue;
      ++scored;
      const vision::Label got = labels.at(x, y);
      if (got == view.truth[i]) ++correct;
      if (view.truth[i] < colors) ++r.confusion[view.truth[i]][got < colors ? got : colors];
    }
  }
  r.scored += scored;
  r.correct += correct;
  if (scored > 0) r.per_view.push_back(static_cast<double>(correct) / static_cast<double>(scored));
}

void summarise(AccuracyResult& r) {
  if (r.scored > 0) r.accuracy = static_cast<double>(r.correct) / static_cast<double>(r.scored);
  if (r.per_view.empty()) return;
  for (double a : r.per_view)
    r.mean += a;
  r.mean /= static_cast<double>(r.per_view.size());
  for (double a : r.per_view)
    r.sd += (a - r.mean) * (a - r.mean);
  r.sd = r.per_view.size() > 1 ? std::sqrt(r.sd / static_cast<double>(r.per_view.size() - 1)) : 0;
}

}  // namespace

std::vector<AccuracyResult> segmentationAccuracies(std::span<const vision::ColorMap* const> maps,
                                                   sim::Renderer& renderer,
                                                   const std::vector<hal::Pose2D>& views,
                                                   double lens_height_m, uint64_t seed) {
  std::vector<AccuracyResult> results(maps.size());
  for (size_t m = 0; m < maps.size(); ++m) {
    const auto colors = static_cast<size_t>(maps[m]->colorCount());
    results[m].confusion.assign(colors, std::vector<int64_t>(colors + 1, 0));
  }
  base::Random rng(seed);
  sim::RenderedView view;
  vision::LabelImage labels;
  for (const hal::Pose2D& p : views) {
    renderer.render({p.x_m, p.y_m, lens_height_m, p.theta_rad, 0.0}, rng, view);
    for (size_t m = 0; m < maps.size(); ++m)
      scoreView(view, *maps[m], labels, results[m]);
  }
  for (AccuracyResult& r : results)
    summarise(r);
  return results;
}

AccuracyResult segmentationAccuracy(const vision::ColorMap& map, sim::Renderer& renderer,
                                    const std::vector<hal::Pose2D>& views, double lens_height_m,
                                    uint64_t seed) {
  const vision::ColorMap* maps[] = {&map};
  return std::move(segmentationAccuracies(maps, renderer, views, lens_height_m, seed).front());
}

base::Expected<AccuracyResult> testViewAccuracy(const vision::ColorMap& map,
                                                const world::World& lit_by, uint64_t seed) {
  const auto scene = sim::buildScene(lit_by);
  if (!scene) return base::Error{scene.error()};
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(lit_by));
  return segmentationAccuracy(map, renderer, testViews(lit_by), planning::cameraHeight(lit_by),
                              seed);
}

std::unique_ptr<vision::ColorMap> groundTruthMap(const world::World& world, sim::Renderer& renderer,
                                                 uint64_t seed) {
  const planning::WorldModel model = planning::toWorldModel(world);
  std::vector<vision::HistogramModel> hist(model.colors.size());
  const world::Field& f = world.field();
  base::Random rng(seed);
  sim::RenderedView view;
  // Training views: a 4 x 2 grid of places, four headings each, with the head
  // tilted a little down and up, so every object is seen from several sides.
  const double lens = planning::cameraHeight(world);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 4; ++k) {
        const double x = f.x_min_m() + (0.125 + 0.25 * i) * (f.x_max_m() - f.x_min_m());
        const double y = f.y_min_m() + (0.25 + 0.5 * j) * (f.y_max_m() - f.y_min_m());
        const double heading = k * std::numbers::pi / 2 + 0.4 * j;
        renderer.render({x, y, lens, heading, (k % 2 == 0 ? -0.1 : 0.05)}, rng, view);
        for (int py = 0; py < view.frame.height_px; ++py) {
          for (int px = 0; px < view.frame.width_px; ++px) {
            const size_t n = static_cast<size_t>(py) * static_cast<size_t>(view.frame.width_px) +
                             static_cast<size_t>(px);
            const uint8_t t = view.truth[n];
            if (t >= hist.size()) continue;
            const uint8_t* c = view.frame.pixel(px, py);
            hist[t].add(vision::Color3{{c[0], c[1], c[2]}});
          }
        }
      }
    }
  }
  // Each cell to the colour with most pixels in it: the histograms' densities
  // weighted by each colour's pixel count (eq. 3 with priors). Under equal
  // priors a rare, concentrated colour took every cell it merely shares:
  // with the poorer camera, corridor 1's white poles took the tube-lit walls,
  // and this map, the learner's yardstick, scored 91.7 % against the learnt
  // map's 97.1 %.
  std::vector<vision::ColorModel> models(model.colors.size());
  vision::ColorMapParams params;
  params.log_priors.assign(model.colors.size(), 0.0);
  for (size_t c = 0; c < hist.size(); ++c) {
    if (hist[c].total() == 0) continue;
    params.log_priors[c] = std::log(static_cast<double>(hist[c].total()));
    models[c] = std::move(hist[c]);
  }
  auto map = std::make_unique<vision::ColorMap>(vision::Quantizer{}, model.colors);
  map->update(models, params);
  return map;
}

}  // namespace autochroma::app
