// Perception on rendered frames of the lab: with the ground-truth colour map,
// the detector's bearings and distances to beacons and goals match the
// renderer's geometry. This ties the detector's projection conventions to the
// simulator's; a mismatch shows here as a bias, before it misleads the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/sim/evaluation.hpp"
#include "perception/landmarks.hpp"
#include "perception/object_detector.hpp"
#include "sim/renderer.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"
#include "world/world_file.hpp"

#ifndef AUTOCHROMA_WORLDS_DIR
#error "AUTOCHROMA_WORLDS_DIR must name the worlds/ directory"
#endif

namespace autochroma::app {
namespace {

struct Seen {
  double bearing_error_rad = 0;
  double distance_ratio = 0;  // measured over true
  bool has_distance = false;
};

class LabPerception : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/lab.textproto");
    ASSERT_TRUE(loaded) << loaded.error();
    world_ = std::move(loaded).value();
    auto scene = sim::buildScene(world_);
    ASSERT_TRUE(scene) << scene.error();
    scene_ = std::make_unique<sim::Scene>(std::move(scene).value());
    renderer_ = std::make_unique<sim::Renderer>(*scene_, planning::cameraIntrinsics(world_));
    map_ = groundTruthMap(world_, *renderer_, 7);
    model_ = planning::toWorldModel(world_);
    detector_ = std::make_unique<perception::ObjectDetector>(perception::buildLandmarkTable(model_),
                                                             planning::cameraIntrinsics(world_));
  }

  // What the detector makes of the frame from `pose` (lens level), per landmark.
  std::vector<std::pair<std::string, Seen>> look(const hal::Pose2D& pose) {
    base::Random rng(3);
    const double lens = planning::cameraHeight(world_);
    renderer_->render({pose.x_m, pose.y_m, lens, pose.theta_rad, 0.0}, rng, view_);
    vision::segmentAndExtract(view_.frame.view(), *map_, labels_, regions_, {12, false});
    detector_->detect(regions_, hal::CameraPose{lens, 0.0, 0.0}, detections_);
    std::vector<std::pair<std::string, Seen>> out;
    for (const perception::Detection& d : detections_) {
      if (d.landmark < 0) continue;
      const auto& l = detector_->landmarks()[static_cast<size_t>(d.landmark)];
      const double dx = l.x_m - pose.x_m;
      const double dy = l.y_m - pose.y_m;
      Seen s;
      s.bearing_error_rad = hal::wrapAngle(d.bearing_rad - (std::atan2(dy, dx) - pose.theta_rad));
      s.distance_ratio = d.distance_m / std::hypot(dx, dy);
      s.has_distance = d.has_distance;
      out.emplace_back(l.name, s);
    }
    return out;
  }

  world::World world_;
  std::unique_ptr<sim::Scene> scene_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<vision::ColorMap> map_;
  planning::WorldModel model_;
  std::unique_ptr<perception::ObjectDetector> detector_;
  sim::RenderedView view_;
  vision::LabelImage labels_;
  vision::RegionExtractor regions_;
  std::vector<perception::Detection> detections_;
};

TEST_F(LabPerception, BeaconBearingsAndDistancesMatchTheGeometry) {
  int beacons = 0;
  // Around the field, each pose turned toward one beacon at a time.
  for (const auto& l : detector_->landmarks()) {
    if (l.name.rfind("beacon", 0) != 0) continue;
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {-1.0, 0.5}, {1.0, -0.5}}) {
      const double heading = std::atan2(l.y_m - y, l.x_m - x);
      for (const auto& [name, seen] : look({x, y, heading})) {
        if (name != l.name) continue;
        ++beacons;
        EXPECT_NEAR(seen.bearing_error_rad, 0.0, 0.03) << name << " from " << x << "," << y;
        ASSERT_TRUE(seen.has_distance) << name << " from " << x << "," << y;
        EXPECT_NEAR(seen.distance_ratio, 1.0, 0.08) << name << " from " << x << "," << y;
      }
    }
  }
  EXPECT_GE(beacons, 10);
}

TEST_F(LabPerception, GoalsGiveBearingsWithinTheirSigmaAndNoDistance) {
  int goals = 0;
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, {-1.0, 0.5}, {1.0, -0.5}, {0.5, 1.0}}) {
    for (const double heading : {0.0, std::numbers::pi}) {
      look({x, y, heading});
      for (const perception::Detection& d : detections_) {
        if (d.kind != perception::DetectionKind::kGoal || d.clipped) continue;
        ++goals;
        const auto& l = detector_->landmarks()[static_cast<size_t>(d.landmark)];
        const double truth = std::atan2(l.y_m - y, l.x_m - x) - heading;
        EXPECT_NEAR(hal::wrapAngle(d.bearing_rad - truth), 0.0, 1.5 * d.bearing_sigma_rad)
            << l.name << " from " << x << "," << y;
        EXPECT_FALSE(d.has_distance) << l.name << ": goal distances are biased (detector)";
      }
    }
  }
  EXPECT_GE(goals, 4);
}

}  // namespace
}  // namespace autochroma::app
