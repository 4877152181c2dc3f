// The localiser the learning robot and the evaluation walk share: camera
// frames segmented with a colour map, the landmarks detected and the particle
// filter corrected, from frames alone; and what it refuses to be built from.
#include "perception/landmark_localiser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "scene.hpp"
#include "support/default_field.hpp"

namespace autochroma::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The camera colour that shows label `l`; unlabelled pixels are mid grey.
vision::Color3 colorOf(vision::Label l) {
  if (l == vision::kUnlabeled) return {{128, 128, 128}};
  return {{static_cast<uint8_t>(20 + 20 * l), static_cast<uint8_t>(60 + 10 * l),
           static_cast<uint8_t>(200 - 10 * l)}};
}

// A map that labels each colour of colorOf() as its label, and nothing else.
vision::ColorMap labellingMap(const planning::WorldModel& world) {
  vision::ColorMap map(vision::Quantizer{}, world.colors);
  for (size_t c = 0; c < world.colors.size(); ++c) {
    const auto l = static_cast<vision::Label>(c);
    map.mutableCells()[map.quantizer().index(colorOf(l))] = l;
  }
  return map;
}

// The frame a camera would give of `scene`'s label image.
hal::Frame frameOf(const autochroma::testing::Scene& scene, int64_t timestamp_us) {
  const vision::LabelImage& labels = scene.image();
  hal::Frame frame(labels.width(), labels.height());
  frame.timestamp_us = timestamp_us;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const vision::Color3 c = colorOf(labels.at(x, y));
      std::copy(c.c.begin(), c.c.end(), frame.pixel(x, y));
    }
  }
  return frame;
}

localization::ParticleFilterParams fieldFilter(const planning::WorldModel& world) {
  localization::ParticleFilterParams params;
  params.bounds = world.bounds;
  params.seed = 11;
  return params;
}

TEST(LandmarkLocaliser, SettlesOnTheTruePoseFromFramesAlone) {
  const planning::WorldModel world = autochroma::testing::defaultField();
  const vision::ColorMap map = labellingMap(world);
  auto made = LandmarkLocaliser::create(buildLandmarkTable(world), hal::CameraIntrinsics{},
                                        fieldFilter(world));
  ASSERT_TRUE(made.ok()) << made.error();
  LandmarkLocaliser& localiser = made.value();
  hal::Pose2D truth{0.5, -0.4, 0.3};
  const hal::Odometry step{0.02, 0.0, 0.01};
  // Half a metre and 20 degrees out, with a belief wide enough to hold the truth.
  ASSERT_TRUE(localiser.start({0.9, -0.1, 0.6}, {0.4, 0.4, 0.4}));
  size_t observed = 0;
  const double pans[] = {-1.2, -0.6, 0.0, 0.6, 1.2, 0.6, 0.0, -0.6};
  for (int k = 0; k < 24; ++k) {
    truth = hal::compose(truth, step);
    localiser.predict(step);
    autochroma::testing::Scene scene(truth, {0.18, pans[k % 8], -0.05});
    scene.drawWorld(world);
    localiser.segment(frameOf(scene, k * 33'333).view(), map);
    ASSERT_EQ(localiser.labels().data(), scene.image().data()) << "the map labels the frame";
    localiser.correct(scene.lens(), k * 33'333);
    observed += localiser.observations().size();
    EXPECT_EQ(localiser.observations().size(), toObservations(localiser.detections()).size());
  }
  EXPECT_GE(observed, 12u);
  const localization::PoseEstimate estimate = localiser.estimate();
  EXPECT_LT(std::hypot(estimate.pose.x_m - truth.x_m, estimate.pose.y_m - truth.y_m), 0.15);
  EXPECT_LT(std::abs(hal::wrapAngle(estimate.pose.theta_rad - truth.theta_rad)), 5 * kDeg);
}

TEST(LandmarkLocaliser, SegmentingAloneMovesNothing) {
  // A robot that does not localise still needs the frame's labels.
  const planning::WorldModel world = autochroma::testing::defaultField();
  const vision::ColorMap map = labellingMap(world);
  LandmarkLocaliser localiser(buildLandmarkTable(world), hal::CameraIntrinsics{},
                              fieldFilter(world));
  ASSERT_TRUE(localiser.start({0.0, 0.0, 0.0}, {0.1, 0.1, 0.1}));
  const localization::PoseEstimate before = localiser.estimate();
  autochroma::testing::Scene scene(
      autochroma::testing::facing(0.0, 0.0, world.regions[1].x_m, world.regions[1].y_m));
  scene.drawWorld(world);
  localiser.segment(frameOf(scene, 0).view(), map);
  EXPECT_EQ(localiser.labels().data(), scene.image().data());
  EXPECT_FALSE(localiser.regions().all().empty());
  EXPECT_TRUE(localiser.detections().empty());
  EXPECT_EQ(localiser.estimate().pose.x_m, before.pose.x_m);
  EXPECT_EQ(localiser.estimate().pose.theta_rad, before.pose.theta_rad);
}

TEST(LandmarkLocaliser, RefusesWhatCannotLocaliseNamingIt) {
  const planning::WorldModel world = autochroma::testing::defaultField();
  const auto refused = [&](const hal::CameraIntrinsics& camera,
                           const localization::ParticleFilterParams& filter,
                           const std::string& naming) {
    const auto made = LandmarkLocaliser::create(buildLandmarkTable(world), camera, filter);
    ASSERT_FALSE(made.ok()) << naming;
    EXPECT_NE(made.error().find(naming), std::string::npos) << made.error();
    EXPECT_FALSE(checkLocaliser(buildLandmarkTable(world), camera, filter).ok());
  };
  hal::CameraIntrinsics no_view;
  no_view.fov_horizontal_rad = 4.0;
  refused(no_view, fieldFilter(world), "fields of view");
  localization::ParticleFilterParams no_particles = fieldFilter(world);
  no_particles.count = 0;
  refused({}, no_particles, "count");
  localization::ParticleFilterParams no_field = fieldFilter(world);
  no_field.bounds = {1.0, -1.0, -2.0, 2.0};
  refused({}, no_field, "bounds");

  LandmarkLocaliser localiser(buildLandmarkTable(world), {}, fieldFilter(world));
  EXPECT_FALSE(localiser.start({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, {}));
  EXPECT_TRUE(localiser.start({0.0, 0.0, 0.0}, {}));
}

}  // namespace
}  // namespace autochroma::perception
