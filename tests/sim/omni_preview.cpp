// sim_omni_preview: pictures of a maze world for people to look at, and a
// rough difficulty check. Not a test: it writes to a directory and prints.
//
//   sim_omni_preview WORLD.textproto OUT_DIR [frames]
//
// Drives the world's route and writes, for `frames` evenly spaced frames
// (default 4), OUT_DIR/<world>_<k>.png: the omni frame beside its ground
// truth (floor green, obstacle red, robot yellow, nothing black). Then it
// trains free-space colour classifiers on the floor pixels of the first half
// of 28 frames along the route and scores the second half per pixel (truth
// labels, omni view; seed 001 scores bird-eye views with laser labels, so
// this is only a guide, over the pixels of the ground within 3 m): the best
// F-measure over thresholds of a one-Gaussian model and a histogram, in RGB
// and normalised RGB (eq. 8).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hal/ycbcr.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/wheeled_robot.hpp"
#include "vision/image_io.hpp"
#include "vision/visualize.hpp"
#include "world/world_file.hpp"

namespace {

using namespace autochroma;

struct Sample {
  std::array<double, 3> rgb;
  bool floor;
};

std::array<double, 3> normalised(const std::array<double, 3>& c) {
  const double s = std::max(1.0, c[0] + c[1] + c[2]);
  return {c[0] * 255 / s, c[1] * 255 / s, c[2] * 255 / s};
}

// Best F-measure over thresholds of `score` (higher: more floor-like).
double bestF(const std::vector<Sample>& test, const std::vector<double>& score) {
  std::vector<size_t> order(test.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return score[a] > score[b]; });
  double positives = 0;
  for (const Sample& s : test)
    positives += s.floor ? 1 : 0;
  double tp = 0, fp = 0, best = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    (test[order[k]].floor ? tp : fp) += 1;
    if (k + 1 < order.size() && score[order[k + 1]] == score[order[k]]) continue;
    const double precision = tp / (tp + fp);
    const double recall = tp / positives;
    if (precision + recall > 0)
      best = std::max(best, 2 * precision * recall / (precision + recall));
  }
  return best;
}

// A one-component Gaussian over the first `dims` channels: minus the
// Mahalanobis distance as the score.
double gaussianF(const std::vector<Sample>& train, const std::vector<Sample>& test, bool norm,
                 int dims) {
  std::array<double, 3> mean{};
  std::array<std::array<double, 3>, 3> cov{};
  int n = 0;
  const auto value = [&](const Sample& s) { return norm ? normalised(s.rgb) : s.rgb; };
  for (const Sample& s : train) {
    if (!s.floor) continue;
    const auto v = value(s);
    for (int i = 0; i < 3; ++i)
      mean[i] += v[i];
    ++n;
  }
  for (double& m : mean)
    m /= n;
  for (const Sample& s : train) {
    if (!s.floor) continue;
    const auto v = value(s);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        cov[i][j] += (v[i] - mean[i]) * (v[j] - mean[j]) / n;
  }
  for (int i = 0; i < 3; ++i)
    cov[i][i] += 1.0;  // regularise
  std::vector<double> score;
  for (const Sample& s : test) {
    const auto v = value(s);
    const double a = v[0] - mean[0];
    const double b = v[1] - mean[1];
    const double c = v[2] - mean[2];
    double d2 = 0;
    if (dims == 2) {
      const double det = cov[0][0] * cov[1][1] - cov[0][1] * cov[1][0];
      d2 = (cov[1][1] * a * a - 2 * cov[0][1] * a * b + cov[0][0] * b * b) / det;
    } else {
      // Solve with the adjugate of the 3x3 covariance.
      const auto& m = cov;
      const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
      const double c01 = m[0][2] * m[2][1] - m[0][1] * m[2][2];
      const double c02 = m[0][1] * m[1][2] - m[0][2] * m[1][1];
      const double c11 = m[0][0] * m[2][2] - m[0][2] * m[2][0];
      const double c12 = m[0][2] * m[1][0] - m[0][0] * m[1][2];
      const double c22 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
      const double det = m[0][0] * c00 + m[0][1] * (m[1][2] * m[2][0] - m[1][0] * m[2][2]) +
                         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      d2 = (a * (c00 * a + c01 * b + c02 * c) + b * (c01 * a + c11 * b + c12 * c) +
            c * (c02 * a + c12 * b + c22 * c)) /
           det;
    }
    score.push_back(-d2);
  }
  return bestF(test, score);
}

double histogramF(const std::vector<Sample>& train, const std::vector<Sample>& test, bool norm,
                  int bins) {
  std::vector<double> h(static_cast<size_t>(bins * bins * bins), 0.0);
  const auto index = [&](const Sample& s) {
    const auto v = norm ? normalised(s.rgb) : s.rgb;
    int k = 0;
    for (int i = 0; i < 3; ++i)
      k = k * bins + std::clamp(static_cast<int>(v[i] * bins / 256.0), 0, bins - 1);
    return static_cast<size_t>(k);
  };
  for (const Sample& s : train)
    if (s.floor) h[index(s)] += 1;
  std::vector<double> score;
  for (const Sample& s : test)
    score.push_back(h[index(s)]);
  return bestF(test, score);
}

vision::RgbImage truthImage(const sim::OmniView& v) {
  vision::RgbImage img(v.frame.width_px, v.frame.height_px);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      uint8_t* p = img.at(x, y);
      switch (v.at(x, y)) {
        case sim::OmniClass::kFloor:
          p[1] = 200;
          break;
        case sim::OmniClass::kObstacle:
          p[0] = 200;
          break;
        case sim::OmniClass::kBody:
          p[0] = p[1] = 220;
          break;
        case sim::OmniClass::kNone:
          break;
      }
    }
  }
  return img;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: sim_omni_preview WORLD.textproto OUT_DIR [frames]\n");
    return 2;
  }
  const int pictures = argc > 3 ? std::max(1, std::atoi(argv[3])) : 4;
  const auto world = planning::loadWorld(argv[1]);
  if (!world) {
    std::fprintf(stderr, "%s\n", world.error().c_str());
    return 1;
  }
  const world::World& w = world.value();
  const auto scene = sim::buildScene(w);
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().c_str());
    return 1;
  }
  const sim::WheeledParams params = sim::wheeledParams(w);
  sim::OmniRenderer renderer(scene.value(), planning::omniIntrinsics(w), sim::omniBody(params));
  sim::WheeledRobot robot(scene.value(), params, planning::startPose(w), 1);

  // Poses along the whole route first, then frames at evenly spaced ones.
  std::vector<hal::Pose2D> poses;
  sim::RouteOperator op = sim::routeOperator(w, params);
  for (int step = 0; step < 40000 && !op.done(); ++step) {
    robot.walk(op.command(robot.truePose()));
    robot.advance(0.05);
    poses.push_back(robot.truePose());
  }
  std::printf("%s: route of %zu steps (%.0f s), done %d\n", w.name().c_str(), poses.size(),
              poses.size() * 0.05, op.done() ? 1 : 0);
  base::Random rng(7);
  sim::OmniView view;
  for (int k = 0; k < pictures; ++k) {
    const size_t i = poses.size() * static_cast<size_t>(k) / static_cast<size_t>(pictures);
    renderer.render(poses[i], rng, view);
    const vision::RgbImage frame = vision::frameToRgb(view.frame.view());
    const vision::RgbImage truth = truthImage(view);
    const std::string out =
        std::string(argv[2]) + "/" + w.name() + "_" + std::to_string(k) + ".png";
    const auto status = vision::writePng(vision::sideBySide({&frame, &truth}), out);
    if (!status) {
      std::fprintf(stderr, "%s\n", status.error().c_str());
      return 1;
    }
    std::printf("wrote %s (pose %.2f %.2f %.0f deg)\n", out.c_str(), poses[i].x_m, poses[i].y_m,
                poses[i].theta_rad * 180 / 3.14159265);
  }

  constexpr int kFrames = 28;
  const hal::OmniIntrinsics omni = renderer.intrinsics();
  const double reach_px = omni.center_y_px - sim::projectGround(omni, 3.0, 0.0).v_px;
  std::vector<Sample> train, test;
  for (int k = 0; k < kFrames; ++k) {
    const size_t i = poses.size() * static_cast<size_t>(2 * k + 1) / (2 * kFrames);
    renderer.render(poses[i], rng, view);
    for (size_t p = 0; p < view.truth.size(); p += 5) {
      const auto t = static_cast<sim::OmniClass>(view.truth[p]);
      if (t != sim::OmniClass::kFloor && t != sim::OmniClass::kObstacle) continue;
      // Only what a bird-eye view of the ground within 3 m keeps.
      const int u = static_cast<int>(p % static_cast<size_t>(view.frame.width_px));
      const int v = static_cast<int>(p / static_cast<size_t>(view.frame.width_px));
      if (std::hypot(u + 0.5 - omni.center_x_px, v + 0.5 - omni.center_y_px) > reach_px) continue;
      const uint8_t* px = view.frame.pixels.data() + 3 * p;
      const auto rgb = hal::ycbcrToRgbExact(px[0], px[1], px[2]);
      (k % 2 == 0 ? train : test)
          .push_back({{rgb[0], rgb[1], rgb[2]}, t == sim::OmniClass::kFloor});
    }
  }
  std::printf("best F over thresholds (omni pixels, truth labels):\n");
  std::printf("  gaussian rgb %.3f   nrgb %.3f\n", gaussianF(train, test, false, 3),
              gaussianF(train, test, true, 2));
  // Seed 001 gives a histogram's bin size: the width of a bin, in 8-bit units.
  for (int width : {7, 12, 22, 40}) {
    const int bins = (256 + width - 1) / width;
    std::printf("  hist size %2d  rgb %.3f   nrgb %.3f\n", width,
                histogramF(train, test, false, bins), histogramF(train, test, true, bins));
  }
  return 0;
}
