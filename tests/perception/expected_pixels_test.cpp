// The map-health monitor's evidence on the simulator's renders: the pixels
// expectedPixels() returns for a colour must show that colour, by the
// renderer's ground truth, from the true pose and from one a little off;
// nothing while the pose is too uncertain; and what stands before an object
// is left out.
#include "perception/expected_pixels.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/renderer.hpp"
#include "vision/lens_rectifier.hpp"
#include "world/configs.hpp"
#include "world/world_file.hpp"

namespace autochroma::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string worldPath(const std::string& name) {
  return std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/" + name;
}

// A world rendered as the firmware sees it: rectified frames, and the
// ground truth through the same rectification.
class Rendered {
 public:
  explicit Rendered(const std::string& file) {
    auto loaded = planning::loadWorldOrConfig(worldPath(file));
    if (!loaded) throw std::runtime_error(loaded.error());
    world_ = std::move(loaded).value();
    model_ = planning::toWorldModel(world_);
    camera_ = planning::cameraIntrinsics(world_);
    lens_height_ = planning::cameraHeight(world_);
    scene_ = std::make_unique<sim::Scene>(sim::buildScene(world_).value());
    renderer_ = std::make_unique<sim::Renderer>(*scene_, camera_);
    rectifier_ = std::make_unique<vision::LensRectifier>(camera_);
  }

  // Renders from `pose` with the head tilted by `tilt`: frame_ and truth_.
  void render(const hal::Pose2D& pose, double tilt_rad = -0.1) {
    base::Random noise(
        static_cast<uint64_t>(1000 * (pose.x_m + 7 * pose.y_m + 3 * pose.theta_rad)));
    renderer_->render({pose.x_m, pose.y_m, lens_height_, pose.theta_rad, tilt_rad}, noise, view_);
    frame_ = rectifier_->rectify(view_.frame);
    truth_ = rectifier_->rectifyMap(view_.truth);
    // The truth as a frame: each pixel's first byte is its colour label, so
    // expectedPixels() on it returns the truth of the pixels it picks.
    truth_frame_ = hal::Frame(frame_.width_px, frame_.height_px);
    for (size_t k = 0; k < truth_.size(); ++k)
      truth_frame_.pixels[3 * k] = truth_[k];
    lens_ = {lens_height_, 0.0, tilt_rad};
  }

  // The truth of the pixels picked from `believed`, of the frame last rendered.
  std::vector<ColorEvidence> truthOf(const hal::Pose2D& believed, double spread_m = -1,
                                     const ExpectedPixelParams& params = {}) {
    std::vector<ColorEvidence> out;
    expectedPixels(model_, believed, spread_m, camera_, lens_, truth_frame_.view(), params, out);
    return out;
  }
  std::vector<ColorEvidence> pixelsOf(const hal::Pose2D& believed,
                                      const ExpectedPixelParams& params = {}) {
    std::vector<ColorEvidence> out;
    expectedPixels(model_, believed, -1, camera_, lens_, frame_.view(), params, out);
    return out;
  }

  const planning::WorldModel& model() const { return model_; }
  const world::World& world() const { return world_; }
  sim::Renderer& renderer() { return *renderer_; }
  hal::Frame& frame() { return frame_; }

 private:
  world::World world_;
  planning::WorldModel model_;
  hal::CameraIntrinsics camera_;
  double lens_height_ = 0.18;
  std::unique_ptr<sim::Scene> scene_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<vision::LensRectifier> rectifier_;
  sim::RenderedView view_;
  hal::Frame frame_;
  std::vector<uint8_t> truth_;
  hal::Frame truth_frame_;
  hal::CameraPose lens_;
};

struct Tally {
  size_t right = 0;
  size_t all = 0;
  std::vector<size_t> per_color_right, per_color_all;
  void add(const std::vector<ColorEvidence>& evidence, size_t colors) {
    per_color_right.resize(colors);
    per_color_all.resize(colors);
    for (const ColorEvidence& e : evidence) {
      for (const vision::Color3& p : e.pixels) {
        const bool ok = p[0] == e.color;
        right += ok ? 1 : 0;
        ++all;
        per_color_right[static_cast<size_t>(e.color)] += ok ? 1 : 0;
        ++per_color_all[static_cast<size_t>(e.color)];
      }
    }
  }
  double share() const { return all == 0 ? 0.0 : static_cast<double>(right) / all; }
  void print(const char* what, const planning::WorldModel& model) const {
    std::printf("%s: %.4f of %zu pixels right;", what, share(), all);
    for (size_t c = 0; c < per_color_all.size(); ++c) {
      if (per_color_all[c] == 0) continue;
      std::printf(" %s %zu/%zu", model.colors[c].c_str(), per_color_right[c], per_color_all[c]);
    }
    std::printf("\n");
  }
};

// Around the lab, looking every way.
std::vector<hal::Pose2D> labViews() {
  std::vector<hal::Pose2D> views;
  for (const auto& [x, y] :
       {std::pair{0.0, 0.0}, {-1.5, 0.8}, {1.5, -0.8}, {-1.0, -1.0}, {1.2, 1.0}}) {
    for (int k = 0; k < 4; ++k)
      views.push_back({x, y, k * std::numbers::pi / 2 + 0.3});
  }
  return views;
}

TEST(ExpectedPixels, FromTheTruePoseThePixelsShowTheirColour) {
  Rendered lab("lab.textproto");
  Tally tally;
  int colours_seen = 0;
  for (const hal::Pose2D& pose : labViews()) {
    lab.render(pose);
    const auto evidence = lab.truthOf(pose);
    colours_seen += static_cast<int>(evidence.size());
    tally.add(evidence, lab.model().colors.size());
  }
  tally.print("lab, true pose", lab.model());
  EXPECT_GE(tally.share(), 0.98);
  EXPECT_GT(tally.all, 20'000U);
  EXPECT_GE(colours_seen, 40) << "two colours a view or more";
}

TEST(ExpectedPixels, InTheCorridorToo) {
  Rendered corridor("corridor1.textproto");
  Tally tally;
  for (const hal::Pose2D& pose : {hal::Pose2D{-3.5, 0.0, 0.0}, hal::Pose2D{0.0, 0.3, 0.2},
                                  hal::Pose2D{2.0, -0.3, std::numbers::pi}}) {
    corridor.render(pose);
    tally.add(corridor.truthOf(pose), corridor.model().colors.size());
  }
  tally.print("corridor1, true pose", corridor.model());
  EXPECT_GE(tally.share(), 0.98);
  EXPECT_GT(tally.all, 2500U);
}

TEST(ExpectedPixels, FromAPoseOffByFiveCentimetresAndThreeDegreesStillRight) {
  Rendered lab("lab.textproto");
  Tally tally;
  int k = 0;
  for (const hal::Pose2D& pose : labViews()) {
    lab.render(pose);
    // The error turns with the view, so every direction is tried.
    const double dir = k++ * 2.4;
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    const hal::Pose2D off{pose.x_m + 0.05 * std::cos(dir), pose.y_m + 0.05 * std::sin(dir),
                          pose.theta_rad + sign * 3 * kDeg};
    tally.add(lab.truthOf(off), lab.model().colors.size());
  }
  tally.print("lab, pose off 5 cm / 3 deg", lab.model());
  EXPECT_GE(tally.share(), 0.95);
  EXPECT_GT(tally.all, 10'000U);
  // Per colour too: the monitor judges each colour by its own pixels, and a
  // small object's box pushed off it would read as a broken colour. Without
  // the pose-error margin (shrink alone) the ball's were 0 of 182.
  for (size_t c = 0; c < tally.per_color_all.size(); ++c) {
    if (tally.per_color_all[c] < 50) continue;
    EXPECT_GE(static_cast<double>(tally.per_color_right[c]) / tally.per_color_all[c], 0.95)
        << lab.model().colors[c];
  }
}

TEST(ExpectedPixels, NothingWhileThePoseIsTooUncertain) {
  Rendered lab("lab.textproto");
  const hal::Pose2D pose{0.0, 0.0, 0.3};
  lab.render(pose);
  const ExpectedPixelParams params;
  EXPECT_FALSE(lab.truthOf(pose, params.max_pose_spread_m).empty());
  EXPECT_FALSE(lab.truthOf(pose, -1.0).empty()) << "unknown spread: taken as certain";
  EXPECT_TRUE(lab.truthOf(pose, params.max_pose_spread_m + 0.01).empty());
  // A frame of another size than the camera's gives nothing.
  std::vector<ColorEvidence> out(3);
  const hal::Frame small(100, 80);
  expectedPixels(lab.model(), pose, -1, planning::cameraIntrinsics(lab.world()), {0.18, 0.0, -0.1},
                 small.view(), params, out);
  EXPECT_TRUE(out.empty());
}

TEST(ExpectedPixels, TheSubsampleKeepsToItsBoundAndTheObjectsAreCounted) {
  Rendered lab("lab.textproto");
  const hal::Pose2D pose{0.0, 0.0, 0.3};
  lab.render(pose);
  ExpectedPixelParams params;
  params.max_pixels_per_color = 100;
  for (const ColorEvidence& e : lab.truthOf(pose, -1, params)) {
    EXPECT_LE(e.pixels.size(), 100U) << e.color;
    EXPECT_GE(e.objects, 1) << e.color;
  }
}

// Both robots stand in the yellow goal: from the field they hide most of it.
TEST(ExpectedPixels, RobotsBeforeTheGoalHideIt) {
  Rendered blocked("configs/robots_block_yellow_goal.textproto");
  Rendered open("lab.textproto");
  const int yellow = [&] {
    const auto& c = blocked.model().colors;
    return static_cast<int>(std::find(c.begin(), c.end(), "yellow") - c.begin());
  }();
  ASSERT_LT(yellow, static_cast<int>(blocked.model().colors.size()));
  Tally tally;
  size_t yellow_blocked = 0;
  size_t yellow_open = 0;
  for (const hal::Pose2D& pose :
       {hal::Pose2D{-0.5, 0.0, std::numbers::pi}, hal::Pose2D{-1.0, 0.3, std::numbers::pi},
        hal::Pose2D{-0.8, -0.4, std::numbers::pi - 0.1}}) {
    blocked.render(pose);
    open.render(pose);
    const auto seen = blocked.truthOf(pose);
    tally.add(seen, blocked.model().colors.size());
    for (const ColorEvidence& e : seen)
      yellow_blocked += e.color == yellow ? e.pixels.size() : 0;
    for (const ColorEvidence& e : open.truthOf(pose))
      yellow_open += e.color == yellow ? e.pixels.size() : 0;
  }
  tally.print("robots before the yellow goal", blocked.model());
  std::printf("yellow pixels: %zu with the robots there, %zu without\n", yellow_blocked,
              yellow_open);
  EXPECT_GE(tally.share(), 0.98);
  ASSERT_GT(tally.per_color_all[static_cast<size_t>(yellow)] + yellow_open, 0U);
  if (tally.per_color_all[static_cast<size_t>(yellow)] > 0) {
    EXPECT_GE(static_cast<double>(tally.per_color_right[static_cast<size_t>(yellow)]) /
                  tally.per_color_all[static_cast<size_t>(yellow)],
              0.98);
  }
  EXPECT_LT(yellow_blocked, yellow_open / 2) << "most of the goal is hidden";
}

}  // namespace
}  // namespace autochroma::perception
