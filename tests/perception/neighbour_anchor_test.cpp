// The known neighbour that anchors a candidate's prediction: found where the
// pose's error moved it, of its size, within reach.
#include "perception/neighbour_anchor.hpp"

#include <gtest/gtest.h>

#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {
namespace {

constexpr vision::Label kYellow = 1;

class NeighbourAnchorTest : public ::testing::Test {
 protected:
  NeighbourAnchorTest() : labels_(camera_.width_px, camera_.height_px) {
    for (int y = 0; y < labels_.height(); ++y)
      for (int x = 0; x < labels_.width(); ++x)
        labels_.at(x, y) = vision::kUnlabeled;
  }
  // A yellow block of w x h pixels with its top-left corner at (x0, y0).
  void paint(int x0, int y0, int w, int h) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        labels_.at(x, y) = kYellow;
  }
  std::optional<ImageOffset> offset(double cx, double cy, double w, double h) {
    regions_.extract(labels_);
    planning::ExpectedView band;
    band.visible = true;
    band.center_x_px = cx;
    band.center_y_px = cy;
    band.width_px = w;
    band.height_px = h;
    return neighbourOffset(regions_, kYellow, band, camera_);
  }

  hal::CameraIntrinsics camera_;
  vision::LabelImage labels_;
  vision::RegionExtractor regions_;
};

TEST_F(NeighbourAnchorTest, TheBandIsFoundWhereThePosesErrorMovedIt) {
  // A band 14 x 12 px predicted at (80, 60) shows 45 px to its right and 3
  // px lower: beyond the candidate search's reach of a quarter image (52 px)
  // for the box beside it, but not the anchor's.
  paint(118, 57, 14, 12);
  const auto off = offset(80.0, 60.0, 14.0, 12.0);
  ASSERT_TRUE(off.has_value());
  EXPECT_DOUBLE_EQ(off->dx_px, 125.0 - 80.0);
  EXPECT_DOUBLE_EQ(off->dy_px, 63.0 - 60.0);
}

TEST_F(NeighbourAnchorTest, ARegionOfAnotherSizeIsNoNeighbour) {
  // The yellow goal, 90 x 30 px, beside the predicted band.
  paint(90, 50, 90, 30);
  EXPECT_FALSE(offset(80.0, 60.0, 14.0, 12.0).has_value());
  // A goal's size is what it would look for in the goal's place.
  EXPECT_TRUE(offset(130.0, 60.0, 80.0, 28.0).has_value());
}

TEST_F(NeighbourAnchorTest, TheNearestWithinReachIsTaken) {
  paint(10, 55, 14, 12);   // 63 px left of the prediction
  paint(110, 55, 14, 12);  // 37 px right
  const auto off = offset(80.0, 61.0, 14.0, 12.0);
  ASSERT_TRUE(off.has_value());
  EXPECT_DOUBLE_EQ(off->dx_px, 37.0);
  // Out of reach (0.4 of 208 px either side) there is nothing.
  EXPECT_FALSE(offset(0.0 - 80.0, 61.0, 14.0, 12.0).has_value());
  // Nor for a neighbour the pose says is out of view.
  regions_.extract(labels_);
  planning::ExpectedView unseen;
  unseen.center_x_px = 117.0;
  unseen.center_y_px = 61.0;
  unseen.width_px = 14.0;
  unseen.height_px = 12.0;
  EXPECT_FALSE(neighbourOffset(regions_, kYellow, unseen, camera_).has_value());
}

TEST_F(NeighbourAnchorTest, ABandCutByTheBorderIsCentredOnWhatShows) {
  // Half a band at the right border: its width is not checked, and its
  // centre is where its pixels are.
  paint(201, 55, 7, 12);
  const auto off = offset(170.0, 61.0, 14.0, 12.0);
  ASSERT_TRUE(off.has_value());
  EXPECT_DOUBLE_EQ(off->dx_px, 204.5 - 170.0);
}

}  // namespace
}  // namespace autochroma::perception
