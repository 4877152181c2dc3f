// The ground station's free-space picture: what the operator reads from a
// fused map (free green, obstacle red, unknown dark, the robot where it is)
// and from one classified view.
#include "groundstation/pictures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "wire/image_messages.hpp"

namespace autochroma::groundstation {
namespace {

using telemetry::FreeSpaceMap;

// A 20 x 10 fused map at 0.1 m with its corner at (-1, -0.5): the left half
// free, the right half obstacle, the top row unknown.
wire::ProbabilityGrid fusedMap() {
  wire::ProbabilityGrid g;
  g.width = 20;
  g.height = 10;
  g.resolution_m = 0.1f;
  g.origin_x_m = -1.0f;
  g.origin_y_m = -0.5f;
  g.frame = FreeSpaceMap::ODOMETRY;
  g.robot_x_m = -0.55f;  // column 4
  g.robot_y_m = -0.25f;  // row 2
  g.robot_theta_rad = 0.0f;
  for (uint32_t y = 0; y < g.height; ++y) {
    for (uint32_t x = 0; x < g.width; ++x) {
      const bool unknown = y == g.height - 1;
      const bool free = x < g.width / 2;
      g.free_probability.push_back(unknown ? std::nanf("") : free ? 1.0f : 0.0f);
      g.occupancy_probability.push_back(unknown ? std::nanf("") : free ? 0.0f : 1.0f);
    }
  }
  return g;
}

TEST(FreeSpacePicture, FreeIsGreenObstacleRedUnknownDarkAndTheRobotYellow) {
  VehicleState state;
  state.free_space = wire::freeSpaceMapMessage(fusedMap());
  auto image = freeSpaceImage(state);
  ASSERT_TRUE(image.has_value());
  ASSERT_EQ(image->width, 20);
  ASSERT_EQ(image->height, 10);
  // Row 0 of the map (lowest y) is the image's bottom row.
  const uint8_t* free = image->at(2, 9);  // map row 0
  EXPECT_GT(free[1], 200);
  EXPECT_LT(free[0], 60);
  const uint8_t* obstacle = image->at(15, 9);
  EXPECT_GT(obstacle[0], 200);
  EXPECT_LT(obstacle[1], 60);
  const uint8_t* unknown = image->at(15, 0);  // the map's top row
  EXPECT_LT(unknown[0], 40);
  EXPECT_GT(unknown[2], unknown[1]);
  // The robot at column 4, map row 2 (image row 7), heading +x.
  const uint8_t* robot = image->at(4, 7);
  EXPECT_EQ(robot[0], 255);
  EXPECT_EQ(robot[1], 220);
  const uint8_t* ahead = image->at(8, 7);
  EXPECT_EQ(ahead[0], 255);
  const uint8_t* behind = image->at(0, 7);
  EXPECT_NE(behind[0], 255);
}

TEST(FreeSpacePicture, OneViewHasNoRobotMarkAndABadMapNoPicture) {
  wire::ProbabilityGrid g = fusedMap();
  g.frame = FreeSpaceMap::VIEW;
  g.occupancy_probability.clear();
  VehicleState state;
  state.free_space = wire::freeSpaceMapMessage(g);
  auto image = freeSpaceImage(state);
  ASSERT_TRUE(image.has_value());
  EXPECT_NE(image->at(4, 7)[0], 255);
  EXPECT_GT(image->at(15, 9)[0], 200);  // not free reads as obstacle

  state.free_space->set_width(21);  // the layers no longer fit
  EXPECT_FALSE(freeSpaceImage(state).has_value());
}

}  // namespace
}  // namespace autochroma::groundstation
