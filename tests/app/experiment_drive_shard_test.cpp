// `experiment freespace-drive` in shards: a drive trial's record read back
// bit for bit, malformed records and settings refused with the field or the
// file and line, and a picture panel through its PPM side file unchanged.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "app/sim/experiment_shard.hpp"
#include "app/sim/freespace_drive_shard.hpp"

namespace autochroma::app {
namespace {

using ::testing::HasSubstr;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

DriveRecord oddRecord() {
  DriveRecord d;
  d.ok = true;
  d.error = "tab\there,\nnewline \\ backslash";
  d.learnt = true;
  d.learnt_f = 0.1 + 0.2;
  DriveTrial& t = d.trial;
  t.world = "maze-normal";
  t.sensing = freespace::drive::Sensing::kCamera;
  t.seed = 3;
  t.route = 2;
  t.run.waypoints = 8;
  t.run.reached = 7;
  t.run.given_up = 1;
  t.run.reached_blocked = 2;
  t.run.completed = false;
  t.run.time_s = 1.0 / 3.0;
  t.run.wall_time_s = 2.5e-7;
  t.run.stats = {11, 0, 400, 17, 3};
  t.collisions = 4;
  t.contact_s = 0.05 * 3;
  t.min_clearance_m = std::numeric_limits<double>::denorm_min();
  t.median_clearance_m = 0.4000000000000001;
  t.travelled_m = 12345.678901234567;
  t.visited = 6;
  d.picture = "freespace-drive.shard-1-of-3.trial-0.ppm 684495 crc32 0a1b2c3d";
  return d;
}

TEST(DriveShard, ARecordReadsBackBitForBit) {
  const DriveRecord d = oddRecord();
  const std::string line = driveRecord(d);
  EXPECT_EQ(line.find('\n'), std::string::npos) << "one record, one line";
  const auto back = parseDriveRecord(line);
  ASSERT_TRUE(back) << back.error();
  const DriveRecord& b = back.value();
  EXPECT_EQ(driveRecord(b), line);
  EXPECT_EQ(b.ok, d.ok);
  EXPECT_EQ(b.error, d.error);
  EXPECT_EQ(b.learnt, d.learnt);
  EXPECT_EQ(b.picture, d.picture);
  EXPECT_EQ(b.trial.world, d.trial.world);
  EXPECT_EQ(b.trial.sensing, d.trial.sensing);
  EXPECT_EQ(b.trial.seed, d.trial.seed);
  EXPECT_EQ(b.trial.route, d.trial.route);
  EXPECT_EQ(b.trial.run.waypoints, d.trial.run.waypoints);
  EXPECT_EQ(b.trial.run.reached, d.trial.run.reached);
  EXPECT_EQ(b.trial.run.given_up, d.trial.run.given_up);
  EXPECT_EQ(b.trial.run.reached_blocked, d.trial.run.reached_blocked);
  EXPECT_EQ(b.trial.run.stats.views_fused, 11);
  EXPECT_EQ(b.trial.run.stats.cycles_turning, 17);
  EXPECT_EQ(b.trial.run.stats.bumps_felt, 3);
  EXPECT_EQ(b.trial.collisions, d.trial.collisions);
  EXPECT_EQ(b.trial.visited, d.trial.visited);
  for (auto [x, y] : {std::pair{b.learnt_f, d.learnt_f},
                      {b.trial.run.time_s, d.trial.run.time_s},
                      {b.trial.run.wall_time_s, d.trial.run.wall_time_s},
                      {b.trial.contact_s, d.trial.contact_s},
                      {b.trial.min_clearance_m, d.trial.min_clearance_m},
                      {b.trial.median_clearance_m, d.trial.median_clearance_m},
                      {b.trial.travelled_m, d.trial.travelled_m}})
    EXPECT_TRUE(sameBits(x, y)) << x << " " << y;
}

TEST(DriveShard, AFailedTrialIsARecordToo) {
  DriveRecord d;
  d.error = "no model for seed 2";
  d.trial.sensing = freespace::drive::Sensing::kBlind;
  d.trial.seed = 2;
  const auto back = parseDriveRecord(driveRecord(d));
  ASSERT_TRUE(back) << back.error();
  EXPECT_FALSE(back.value().ok);
  EXPECT_EQ(back.value().error, "no model for seed 2");
  EXPECT_EQ(back.value().trial.sensing, freespace::drive::Sensing::kBlind);
}

TEST(DriveShard, AMalformedRecordNamesItsField) {
  const std::string line = driveRecord(oddRecord());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = line;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const auto error = [](const std::string& fields) {
    const auto r = parseDriveRecord(fields);
    return r ? std::string("accepted") : r.error();
  };
  EXPECT_THAT(error(line.substr(0, line.rfind("\tpicture="))),
              HasSubstr("field 'picture' missing"));
  EXPECT_THAT(error(replaced("time_s=", "time_s=x")), HasSubstr("field 'time_s'"));
  EXPECT_THAT(error(replaced("robot=camera", "robot=sonar")), HasSubstr("field 'robot'"));
  EXPECT_THAT(error(replaced("seed=3", "seed=-3")), HasSubstr("field 'seed'"));
  EXPECT_THAT(error(replaced("visited=6", "visited=9")), HasSubstr("more than the route's 8"));
  EXPECT_THAT(error(replaced("\twaypoints=8", "")), HasSubstr("'waypoints' expected"));
  EXPECT_THAT(error(line + "\textra=1"), HasSubstr("unexpected field 'extra=1'"));
}

DrivePlan aPlan() {
  DrivePlan p;
  p.seeds = 2;
  p.world = "maze-normal";
  p.world_digest = "1234abcd";
  p.max_time_s = 5.0;
  p.legs_per_route = 7;
  p.routes = 4;
  p.route_m = 31.0 / 3.0;
  return p;
}

ShardFile parsed(const std::string& text) {
  auto file = parseShardFile("dir/freespace-drive.shard-1-of-1.txt", text);
  EXPECT_TRUE(file) << file.error();
  return file ? std::move(file).value() : ShardFile{};
}

TEST(DriveShard, ThePlanReadsBackFromTheSettings) {
  const DrivePlan p = aPlan();
  const ShardFile file =
      parsed(shardFileText("freespace-drive", drivePlanSettings(p), {1, 1}, p.trials(), [&] {
        std::vector<std::pair<size_t, std::string>> records;
        for (size_t i = 0; i < p.trials(); ++i)
          records.emplace_back(i, "");
        return records;
      }()));
  const auto back = drivePlanFromSettings(file.settings);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back.value().seeds, 2);
  EXPECT_EQ(back.value().routes, 4);
  EXPECT_EQ(back.value().trials(), 24u);
  EXPECT_EQ(back.value().world, "maze-normal");
  EXPECT_TRUE(sameBits(back.value().route_m, p.route_m));
  EXPECT_TRUE(sameBits(back.value().max_time_s, 5.0));
}

TEST(DriveShard, ABadSettingNamesTheFileAndLine) {
  auto settings = drivePlanSettings(aPlan());
  settings[5].second = "0";  // routes: line 8 (magic, experiment, 5 settings before it)
  const ShardFile file = parsed(shardFileText("freespace-drive", settings, {1, 1}, 0, {}));
  const auto back = drivePlanFromSettings(file.settings);
  ASSERT_FALSE(back);
  EXPECT_THAT(back.error(), HasSubstr("dir/freespace-drive.shard-1-of-1.txt:8: routes: '0'"));
  settings = drivePlanSettings(aPlan());
  settings.erase(settings.begin() + 3);
  const auto missing = drivePlanFromSettings(
      parsed(shardFileText("freespace-drive", settings, {1, 1}, 0, {})).settings);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error(),
              HasSubstr(":6: setting 'max-time' expected, found 'legs-per-route'"));
}

TEST(DriveShard, APanelComesBackFromItsPpmPixelForPixel) {
  cv::Mat panel(5, 7, CV_8UC3);
  for (int y = 0; y < panel.rows; ++y)
    for (int x = 0; x < panel.cols; ++x)
      panel.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uint8_t>(x * 30), static_cast<uint8_t>(y),
                                            static_cast<uint8_t>(x * y + 1));
  const std::string ppm = panelPpm(panel);
  EXPECT_EQ(ppm.rfind("P6\n7 5\n255\n", 0), 0u);
  EXPECT_EQ(ppm.size(), 11u + 7 * 5 * 3);
  const auto back = parsePanelPpm(ppm);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(cv::norm(back.value(), panel, cv::NORM_INF), 0.0);
  const auto short_one = parsePanelPpm(ppm.substr(0, ppm.size() - 1));
  ASSERT_FALSE(short_one);
  EXPECT_THAT(short_one.error(), HasSubstr("104 bytes of pixels, not 105 at byte 11"));
  EXPECT_FALSE(parsePanelPpm("P5\n7 5\n255\n"));
}

}  // namespace
}  // namespace autochroma::app
