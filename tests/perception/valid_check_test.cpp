// Valid() on hand-drawn label images: a region shaped like the object passes;
// a model that also labels the wall, or the room, does not.
#include "perception/valid_check.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "vision/color_map.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {
namespace {

constexpr int kWidth = 208;
constexpr int kHeight = 160;
constexpr vision::Label kColor = 2;

vision::LabelImage blank() {
  vision::LabelImage labels(kWidth, kHeight);
  std::fill(labels.data().begin(), labels.data().end(), vision::kUnlabeled);
  return labels;
}

void paint(vision::LabelImage& labels, const planning::ImageBox& b, vision::Label label) {
  for (int y = b.y0; y < b.y1; ++y)
    for (int x = b.x0; x < b.x1; ++x)
      labels.at(x, y) = label;
}

// An object predicted 20 x 40 px, centred at (100, 80).
planning::ExpectedView objectView() {
  planning::ExpectedView v;
  v.visible = true;
  v.center_x_px = 100;
  v.center_y_px = 80;
  v.width_px = 20;
  v.height_px = 40;
  v.face_width_px = 20;
  return v;
}

constexpr planning::ImageBox kPredicted{90, 60, 110, 100};
constexpr planning::ImageBox kGrown{80, 40, 120, 120};  // twice the object

bool valid(const vision::LabelImage& labels) {
  vision::RegionExtractor regions;
  regions.extract(labels);
  return showsOnlyAt(labels, regions, kColor, kPredicted, kGrown, objectView(), false, 2.0,
                     ValidParams{});
}

TEST(ValidCheck, CountInBoxCountsOneLabelInsideTheBoxOnly) {
  vision::LabelImage labels = blank();
  paint(labels, {10, 10, 20, 20}, kColor);
  paint(labels, {15, 15, 30, 30}, kColor + 1);
  EXPECT_EQ(countInBox(labels, {0, 0, 15, 15}, kColor), 25);
  EXPECT_EQ(countInBox(labels, {0, 0, kWidth, kHeight}, kColor), 100 - 25);
  EXPECT_EQ(countInBox(labels, {0, 0, kWidth, kHeight}, kColor + 1), 225);
}

TEST(ValidCheck, ARegionShapedLikeTheObjectWhereItShouldBePasses) {
  vision::LabelImage labels = blank();
  paint(labels, {93, 62, 111, 98}, kColor);  // a little off, a little small
  EXPECT_TRUE(valid(labels));
}

TEST(ValidCheck, NothingOfTheColourNearThePredictionFails) {
  vision::LabelImage labels = blank();
  paint(labels, {10, 62, 28, 98}, kColor);  // the right size, far from the prediction
  EXPECT_FALSE(valid(labels));
}

TEST(ValidCheck, ARegionThreeTimesTheObjectsWidthFails) {
  // A model of the wall behind the object labels the object and the wall.
  vision::LabelImage labels = blank();
  paint(labels, {70, 60, 130, 100}, kColor);
  EXPECT_FALSE(valid(labels));
}

TEST(ValidCheck, ARegionCutByTheImageBorderIsNotJudgedByThatSide) {
  vision::LabelImage labels = blank();
  paint(labels, {93, 0, 111, 98}, kColor);  // its top is out of the image: taller, but cut
  EXPECT_TRUE(valid(labels));
}

TEST(ValidCheck, TheColourSpillingOverTheImageFails) {
  vision::LabelImage labels = blank();
  paint(labels, {93, 62, 111, 98}, kColor);
  // The object's 648 px allow 2 x 648 + 2 % of the 30,080 outside = 1,898 px of spill.
  paint(labels, {0, 130, 70, 150}, kColor);  // 1,400 px: allowed
  EXPECT_TRUE(valid(labels));
  paint(labels, {0, 130, 100, 150}, kColor);  // 2,000 px: too many
  EXPECT_FALSE(valid(labels));
}

// A world with one standing object (a pole at 1 m) and a floor of another colour.
planning::WorldModel poleOnAFloor() {
  planning::WorldModel world;
  world.colors = {"white", "floor", "pink"};
  planning::CandidateRegion pole;
  pole.object = "pole";
  pole.color = 0;
  pole.x_m = 1.0;
  pole.z_m = 0.1;
  pole.width_m = 0.1;
  pole.height_m = 0.2;
  pole.depth_m = 0.1;
  planning::CandidateRegion floor;
  floor.object = "floor";
  floor.color = 1;
  floor.on_floor = true;
  floor.width_m = 4.0;
  floor.height_m = 4.0;
  world.regions = {pole, floor};
  return world;
}

hal::CameraIntrinsics ers7() {
  hal::CameraIntrinsics c;
  c.width_px = kWidth;
  c.height_px = kHeight;
  return c;
}

TEST(ValidCheck, AnObjectsColourOverTheRoomPaintsIt) {
  const planning::WorldModel world = poleOnAFloor();
  const hal::CameraIntrinsics camera = ers7();
  const hal::CameraPose lens{0.18, 0.0, 0.0};
  std::vector<int> top;
  vision::LabelImage labels = blank();
  // The top rows are above every standing object in view: the room.
  paint(labels, {0, 0, kWidth, 2}, 2);
  EXPECT_FALSE(paintsTheRoom(labels, world, 2, {}, camera, lens, ValidParams{}, top));
  paint(labels, {0, 0, kWidth, 20}, 2);
  EXPECT_TRUE(paintsTheRoom(labels, world, 2, {}, camera, lens, ValidParams{}, top));
  // A floor's colour may cover the room (corridor 1's "wall and ground").
  paint(labels, {0, 0, kWidth, 20}, 1);
  EXPECT_FALSE(paintsTheRoom(labels, world, 1, {}, camera, lens, ValidParams{}, top));
}

}  // namespace
}  // namespace autochroma::perception
