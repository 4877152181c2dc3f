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
#include <numbers>
#include <string>
#include <vector>

#include "rendered_world.hpp"
#include "world/world_file.hpp"

namespace autochroma::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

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
  testing::RenderedWorld lab("lab.textproto");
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
  EXPECT_GT(tally.all, 6'000U);
  EXPECT_GE(colours_seen, 40) << "two colours a view or more";
}

TEST(ExpectedPixels, InTheCorridorToo) {
  testing::RenderedWorld corridor("corridor1.textproto");
  Tally tally;
  for (const hal::Pose2D& pose : {hal::Pose2D{-3.5, 0.0, 0.0}, hal::Pose2D{0.0, 0.3, 0.2},
                                  hal::Pose2D{2.0, -0.3, std::numbers::pi}}) {
    corridor.render(pose);
    tally.add(corridor.truthOf(pose), corridor.model().colors.size());
  }
  tally.print("corridor1, true pose", corridor.model());
  EXPECT_GE(tally.share(), 0.98);
  EXPECT_GT(tally.all, 500U);
}

TEST(ExpectedPixels, FromAPoseOffByFiveCentimetresAndThreeDegreesStillRight) {
  testing::RenderedWorld lab("lab.textproto");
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
  EXPECT_GT(tally.all, 6'000U);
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
  testing::RenderedWorld lab("lab.textproto");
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
  testing::RenderedWorld lab("lab.textproto");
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
  testing::RenderedWorld blocked("configs/robots_block_yellow_goal.textproto");
  testing::RenderedWorld open("lab.textproto");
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
