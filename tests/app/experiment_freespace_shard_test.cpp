// `experiment freespace` in shards: a trial's sweep grids and automatic
// choices read back from its record bit for bit, and a bad grid is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/sim/freespace_constancy_shard.hpp"
#include "app/sim/freespace_shard.hpp"

namespace autochroma::app {
namespace {

using ::testing::HasSubstr;

FreeSpaceTrialResult oddTrial() {
  FreeSpaceTrialResult t;
  t.maze = 1;
  t.seed = 102;
  t.ok = true;
  t.wall_s = 40.123;
  t.label_f = 0.1 + 0.2;
  for (const SweepSetting& s : sweepSettings()) {
    SweepGrid g;
    g.setting = s;
    g.ns = {1, 2, 3};
    g.thetas = {1e-5, 1.0 / 3.0};
    g.f = {{0.5, 0.6}, {2.0 / 3.0, 0.7}, {0.8, 1.0 / 7.0}};
    g.parameters = {10, 20, 64000};
    t.grids.push_back(g);
    t.choices.per_setting.push_back({s.kind, s.space, 2, 0.003, 0.81, 0.79});
  }
  t.choices.overall = t.choices.per_setting.back();
  t.choices.overall_trained = {"hist hs", 0.88, 0.9, 0.004, 12};
  t.choices.selection_cpu_s = 3.25;
  t.choices.fits = 123;
  t.choices.before = {{"gmm nrgb K by BIC", 0.7, 0.71, 0.01, 3}};
  t.choices.after = {{"gmm nrgb", 0.75, 0.76, 0.02, 2}};
  return t;
}

TEST(FreeSpaceRecord, ATrialReadsBackBitForBit) {
  const FreeSpaceTrialResult t = oddTrial();
  const std::string line = freeSpaceRecord(t);
  const auto back = parseFreeSpaceRecord(line);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(freeSpaceRecord(back.value()), line);
  const FreeSpaceTrialResult& b = back.value();
  ASSERT_EQ(b.grids.size(), sweepSettings().size());
  EXPECT_EQ(b.grids[4].setting.kind, sweepSettings()[4].kind);
  EXPECT_EQ(b.grids[4].setting.space, sweepSettings()[4].space);
  const double f = b.grids[2].f[1][0];
  const double want = 2.0 / 3.0;
  EXPECT_EQ(std::memcmp(&f, &want, sizeof f), 0);
  EXPECT_EQ(b.grids[0].parameters[2], 64000u);
  EXPECT_EQ(b.choices.overall_trained.what, "hist hs");
  EXPECT_EQ(b.choices.fits, 123u);
  ASSERT_EQ(b.choices.after.size(), 1u);
  EXPECT_EQ(b.choices.after[0].n, 2);
}

TEST(FreeSpaceRecord, AGridOfTheWrongSizeIsRefused) {
  FreeSpaceTrialResult t = oddTrial();
  std::string line = freeSpaceRecord(t);
  line.replace(line.find("\tthetas=") + 8, 0, "0.5,");
  EXPECT_THAT(parseFreeSpaceRecord(line).error(), HasSubstr("grid 1: 'f' must hold ns x thetas"));
  EXPECT_THAT(parseFreeSpaceRecord("maze=3\tseed=101").error(), HasSubstr("out of range"));
}

TEST(FreeSpaceRecord, TheSettingsNameTheFileAndLine) {
  const std::vector<std::string> mazes = {"maze-normal", "maze-colored"};
  std::vector<ShardSetting> settings;
  for (const auto& [k, v] : freeSpaceSettings(4, 101, mazes, {"crc32 1", "crc32 2"}))
    settings.push_back({k, v, "f.txt", 3 + static_cast<int>(settings.size())});
  ASSERT_EQ(settings.size(), 4u);
  const auto trials = freeSpaceTrialsFromSettings(settings, 101, mazes);
  ASSERT_TRUE(trials) << trials.error();
  EXPECT_EQ(trials.value(), 4);
  settings[1].value = "7";
  EXPECT_THAT(freeSpaceTrialsFromSettings(settings, 101, mazes).error(),
              HasSubstr("f.txt:4: first-seed: 7"));
}

ConstancyTrial oddConstancyTrial() {
  ConstancyTrial t;
  t.seed = 103;
  for (WorldResult* w : {&t.changed, &t.control}) {
    w->ok = true;
    w->label_f = 0.1 + 0.2;
    for (int i = 0; i < 3; ++i) {
      SettingResult s;
      s.ok = i != 1;
      s.error = s.ok ? "" : "no\tfit";
      s.auto_f_laser = 1.0 / (3 + i);
      s.auto_f_truth = 2.0 / 7.0;
      s.auto_theta = 1e-4;
      s.ns = {1, 2};
      s.thetas = {0.01, 0.1, 1.0 / 3.0};
      s.f_laser = {{0.1, 0.2, 0.3}, {0.4, 0.5, 2.0 / 3.0}};
      s.f_truth = {{0.6, 0.7, 0.8}, {0.9, 1.0, 1.0 / 9.0}};
      w->settings.push_back(s);
    }
  }
  t.train_same = 14;
  t.train_total = 14;
  t.test_changed = 13;
  t.test_total = 14;
  return t;
}

TEST(ConstancyRecord, ATrialReadsBackBitForBit) {
  const ConstancyTrial t = oddConstancyTrial();
  const std::string line = constancyRecord(t, "p.png 3 crc32 00000000");
  const auto back = parseConstancyRecord(line);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(constancyRecord(back.value().trial, back.value().picture), line);
  EXPECT_EQ(back.value().picture, "p.png 3 crc32 00000000");
  const SettingResult& s = back.value().trial.control.settings[2];
  ASSERT_EQ(s.f_truth.size(), 2u);
  const double want = 1.0 / 9.0;
  EXPECT_EQ(std::memcmp(&s.f_truth[1][2], &want, sizeof want), 0);
  EXPECT_EQ(back.value().trial.changed.settings[1].error, "no\tfit");
  std::string bad = line;
  bad.replace(bad.find("\tf_laser=") + 9, 0, "0.5,");
  EXPECT_THAT(parseConstancyRecord(bad).error(), HasSubstr("field 'f_laser': 7 values"));
}

// The picture travels beside the shard file; merge takes it only when its
// size and CRC are the record's.
TEST(ConstancyRecord, ASideFileIsCheckedBySizeAndCrc) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "side_file_test";
  std::filesystem::create_directories(dir);
  const std::string bytes("\x89PNG\r\n\x1a\n-a-picture", 19);
  std::ofstream(dir / "p.png", std::ios::binary) << bytes;
  const std::string description = sideFileDescription("p.png", bytes);
  EXPECT_THAT(description, HasSubstr("p.png 19 crc32 "));
  const auto read = readSideFile(dir.string(), description);
  ASSERT_TRUE(read) << read.error();
  EXPECT_EQ(read.value(), bytes);
  std::ofstream(dir / "p.png", std::ios::binary) << bytes.substr(0, 18) << "X";
  EXPECT_THAT(readSideFile(dir.string(), description).error(),
              HasSubstr("not the file this shard wrote"));
  EXPECT_THAT(readSideFile(dir.string(), "../p.png 19 crc32 0").error(),
              HasSubstr("is not 'NAME SIZE crc32 XXXXXXXX'"));
  EXPECT_THAT(readSideFile(dir.string(), "q.png 19 crc32 0").error(), HasSubstr("q.png"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::app
