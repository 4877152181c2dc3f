// What --export writes for an operator: the thumbnail enlarged to a useful
// size under a title naming the vehicle, its state and the times, with a
// legend of its colours; the free-space map with metre axes and a legend;
// the colour map with titled tiles. The pictures' own pixels stay as the
// dashboard's images have them, only enlarged.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "groundstation/pictures.hpp"
#include "support/picture_search.hpp"
#include "vision/image_io.hpp"
#include "vision/wire/model_messages.hpp"
#include "wire/image_messages.hpp"

namespace autochroma::groundstation {
namespace {

using autochroma::testing::countColor;
using autochroma::testing::countText;

constexpr const char* kStamp = "2026-12-24T23:10:05Z";

VehicleState learningVehicle() {
  VehicleState state;
  state.sysid = 3;
  state.state_path = "Learning > Moving";
  vision::LabelImage labels(70, 54);  // what the robot streams
  for (int y = 0; y < 54; ++y) {
    for (int x = 0; x < 70; ++x)
      labels.at(x, y) = x < 20 ? vision::Label{0} : x < 30 ? vision::Label{1} : vision::kUnlabeled;
  }
  state.thumbnail = labels;
  for (int c = 0; c < 2; ++c) {
    vision::GaussianModel g;
    g.add(vision::Color3{{120, static_cast<uint8_t>(c == 0 ? 150 : 60), 200}});
    g.add(vision::Color3{{130, static_cast<uint8_t>(c == 0 ? 154 : 64), 196}});
    g.add(vision::Color3{{125, static_cast<uint8_t>(c == 0 ? 152 : 62), 198}});
    ColorRow row;
    row.index = c;
    row.model = vision::colorModelMessage(g, {c == 0 ? "pink" : "yellow", 0.5, 3, true, 1, 1.0});
    state.colors.push_back(row);
  }
  return state;
}

TEST(ExportPictures, TheThumbnailIsEnlargedTitledAndHasALegend) {
  VehicleState state = learningVehicle();
  state.thumbnail_time_us = 12'345'678;
  const auto picture = thumbnailPicture(state, kStamp);
  ASSERT_TRUE(picture.has_value());
  EXPECT_GE(picture->width, kThumbnailExportWidth);
  EXPECT_GE(picture->height, 54 * 5);
  const int s = vision::textScaleForWidth(70 * 5);
  for (const char* text : {"vehicle 3: Learning > Moving", "pink", "yellow", "unlabelled",
                           "robot time 12.3 s", "exported 2026-12-24T23:10:05Z"})
    EXPECT_EQ(countText(*picture, text, s), 1) << text;
  // x5 nearest neighbour: each label pixel is 25, plus its legend swatch.
  const int swatch = (vision::kGlyphHeight * s - 2) * (vision::kGlyphHeight * s - 2);
  const vision::Color3 pink = vision::displayColor("pink", 0);
  EXPECT_EQ(countColor(*picture, pink), 20 * 54 * 25 + swatch);
  // Without the robot's time the line is left out, not made up.
  state.thumbnail_time_us.reset();
  EXPECT_EQ(countText(*thumbnailPicture(state, kStamp), "robot time", s), 0);
}

TEST(ExportPictures, FreeSpaceHasMetreAxesAndALegend) {
  wire::ProbabilityGrid g;
  g.width = 40;
  g.height = 20;
  g.resolution_m = 0.05f;
  g.origin_x_m = -1.0f;
  g.origin_y_m = -0.5f;
  g.frame = telemetry::FreeSpaceMap::ODOMETRY;
  for (uint32_t i = 0; i < g.width * g.height; ++i) {
    g.free_probability.push_back(i % g.width < 20 ? 1.0f : 0.0f);
    g.occupancy_probability.push_back(i % g.width < 20 ? 0.0f : 1.0f);
  }
  VehicleState state;
  state.sysid = 2;
  state.free_space = wire::freeSpaceMapMessage(g);
  const auto picture = freeSpacePicture(state, kStamp);
  ASSERT_TRUE(picture.has_value());
  EXPECT_GE(picture->width, kFreeSpaceExportWidth);
  const int s = vision::textScaleForWidth(40 * 10);
  for (const char* text : {"x (m, odometry)", "free", "obstacle", "unknown", "robot", "-1.0", "0.5",
                           "-0.5", "0.0", "cell 0.05 m, 40 x 20 cells"})
    EXPECT_GE(countText(*picture, text, s), 1) << text;
}

TEST(ExportPictures, WritesTheLabelledPicturesAtTheirSizes) {
  const VehicleState state = learningVehicle();
  const std::string dir =
      (std::filesystem::temp_directory_path() / "autochroma-export-pictures-test").string();
  std::filesystem::remove_all(dir);
  const auto written = exportPictures(state, dir, kStamp);
  ASSERT_TRUE(written.ok()) << written.error();
  ASSERT_EQ(written.value().size(), 2U);  // no free-space map yet
  const auto thumb = vision::readImageAsFrame(dir + "/thumbnail.png");
  ASSERT_TRUE(thumb.ok()) << thumb.error();
  EXPECT_EQ(thumb.value().width_px, thumbnailPicture(state, kStamp)->width);
  EXPECT_EQ(thumb.value().height_px, thumbnailPicture(state, kStamp)->height);
  const auto map = colorMapPicture(state, kStamp);
  ASSERT_TRUE(map.has_value());
  EXPECT_EQ(countText(*map, "Y 128-129", 2), 1);
  EXPECT_EQ(countText(*map, "no digest from the robot yet", 3), 1);
  const auto slices = vision::readImageAsFrame(dir + "/colormap-slices.png");
  ASSERT_TRUE(slices.ok()) << slices.error();
  EXPECT_EQ(slices.value().width_px, map->width);
  std::filesystem::remove_all(dir);
}

TEST(ExportPictures, TheExportTimeIsIso8601InUtc) {
  EXPECT_EQ(utcStamp(std::chrono::system_clock::time_point(std::chrono::seconds(1'798'153'805))),
            "2026-12-24T23:10:05Z");
}

}  // namespace
}  // namespace autochroma::groundstation
