// The free-space robot on the simulator for one short drive of the normal
// maze (the first eight legs of its route, with two turns about): the laser's
// labels from scan-matched poses beside those from dead reckoning, from the
// same scans and the same views, both scored against the renderer's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "free_space/free_space_robot.hpp"
#include "freespace/laser_labeler.hpp"
#include "sim/wheeled_robot.hpp"
#include "sim/wheeled_robot_hal.hpp"
#include "world/world_file.hpp"

namespace autochroma::free_space {
namespace {

// The route's first legs, driven by watching the true pose, as the paper's
// operator did.
class ShortRoute final : public Operator {
 public:
  ShortRoute(const world::World& world, const sim::WheeledRobot& robot, int legs)
      : robot_(robot),
        turn_radps_(robot.params().max_turn_radps),
        route_({}, kSpeedMps, turn_radps_) {
    hal::Pose2D at{world.start().x_m(), world.start().y_m(), 0.0};
    for (int i = 0; i < legs && i < world.wheeled().route_size(); ++i) {
      const world::Pose2& p = world.wheeled().route(i);
      length_m_ += std::hypot(p.x_m() - at.x_m, p.y_m() - at.y_m);
      at = {p.x_m(), p.y_m(), 0.0};
      way_.push_back(at);
    }
  }
  void restart(bool /*reversed*/) override {
    route_ = sim::RouteOperator(way_, kSpeedMps, turn_radps_);
  }
  hal::WalkCommand command() override { return route_.command(robot_.truePose()); }
  bool finished() const override { return route_.done(); }
  double routeLength() const override { return length_m_; }

 private:
  static constexpr double kSpeedMps = 0.35;  // the maze's route_speed_mps
  const sim::WheeledRobot& robot_;
  double turn_radps_;
  std::vector<hal::Pose2D> way_;
  sim::RouteOperator route_;
  double length_m_ = 0.0;
};

TEST(FreeSpaceScanMatching, LabelsBeatDeadReckoningOnAShortDriveOfTheNormalMaze) {
  auto loaded = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/maze-normal.textproto");
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const world::World& world = loaded.value();
  auto built = sim::WheeledRobotHal::build(world, {planning::omniIntrinsics(world), 1});
  ASSERT_TRUE(built.ok()) << built.error();
  sim::WheeledRobotHal& sim = *built.value();
  ShortRoute route(world, sim.robot(), 8);

  FreeSpaceRobotParams params;
  params.laser_mount = planning::laserMount(world);
  params.train_views = 4;
  params.test_views = 4;
  params.held_out_views = 0;
  params.frames_per_view_kept = 1;
  params.compare_dead_reckoning = true;
  FreeSpaceRobot robot(*sim.omniCamera(), *sim.rangeSensor(), sim.locomotion(), route, params);
  robot.setTruthSource([&sim](cv::Mat& truth) {
    const sim::OmniView& view = sim.omni().lastView();
    truth.create(view.frame.height_px, view.frame.width_px, CV_8UC1);
    for (size_t i = 0; i < view.truth.size(); ++i) {
      const auto c = static_cast<sim::OmniClass>(view.truth[i]);
      truth.data[i] = c == sim::OmniClass::kFloor      ? freespace::kFree
                      : c == sim::OmniClass::kObstacle ? freespace::kObstacle
                                                       : freespace::kUnknown;
    }
  });
  robot.setTruePoseSource([&sim] { return sim.robot().truePose(); });

  robot.startAttempt();
  robot.resumeCollecting();
  for (int cycle = 0; cycle < 2000 && !robot.routeFinished() && !robot.enoughFrames(); ++cycle) {
    sim.endCycle(0.05);
    if (robot.sense()) robot.collectFrame();
    robot.drive();
  }
  ASSERT_TRUE(robot.enoughFrames());
  robot.labelFrames();

  const freespace::Confusion& matched = robot.labelQuality().truth;
  const freespace::Confusion& dead_reckoning = robot.labelQualityDeadReckoning().truth;
  RecordProperty("labels_f_matched", std::to_string(matched.f()));
  RecordProperty("labels_f_dead_reckoning", std::to_string(dead_reckoning.f()));
  ASSERT_GT(matched.total(), 100000U);
  EXPECT_GT(dead_reckoning.total(), matched.total() / 2);
  EXPECT_GE(matched.f(), 0.98) << "dead reckoning " << dead_reckoning.f();
  EXPECT_GT(matched.f(), dead_reckoning.f() + 0.01);
  EXPECT_GT(matched.precision(), dead_reckoning.precision());

  // The pose each view's scans were placed at, relative to the view's own.
  const PoseErrors estimate = robot.poseErrors();
  const PoseErrors odometry = robot.deadReckoningPoseErrors();
  RecordProperty("window_max_m_matched", std::to_string(estimate.window_max_m));
  RecordProperty("window_max_m_dead_reckoning", std::to_string(odometry.window_max_m));
  EXPECT_EQ(estimate.views, 8);
  EXPECT_LT(estimate.window_max_m, odometry.window_max_m);
  EXPECT_LT(estimate.window_mean_m, 0.01);
  EXPECT_LT(estimate.max_m, odometry.max_m);
  EXPECT_GT(robot.scanMatchCounts().matched, 100);
}

}  // namespace
}  // namespace autochroma::free_space
