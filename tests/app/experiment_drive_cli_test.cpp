// `autochroma-lab experiment freespace-drive` in three shards, merged, gives
// the unsharded run's tables and picture byte for byte, on the cheapest plan
// (one seed, maze-normal's four routes, 5 robot seconds a route). The
// learning dominates: about 20 s of CPU for the pair, so this binary is
// integration only (not in the sanitizer build).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#ifndef AUTOCHROMA_LAB_BINARY
#error "AUTOCHROMA_LAB_BINARY must name the autochroma-lab executable"
#endif

namespace autochroma {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

class ExperimentDriveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "experiment_drive_cli_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  int lab(const std::vector<std::string>& args) {
    std::string command = std::string("'") + AUTOCHROMA_LAB_BINARY + "' experiment";
    for (const std::string& a : args)
      command += " '" + a + "'";
    command += " >'" + (dir_ / "stdout").string() + "' 2>'" + (dir_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    err_ = readText(dir_ / "stderr");
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int experiment(std::vector<std::string> args, const std::string& out_name) {
    args.insert(args.end(), {"--worlds", std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds", "--out",
                             (dir_ / out_name).string()});
    return lab(args);
  }
  int merge(const std::vector<std::string>& dirs, const std::string& out_name) {
    std::vector<std::string> args = {"merge"};
    for (const std::string& d : dirs)
      args.push_back((dir_ / d).string());
    args.insert(args.end(), {"--out", (dir_ / out_name).string()});
    return lab(args);
  }

  fs::path dir_;
  std::string err_;
};

TEST_F(ExperimentDriveCli, ThreeShardsMergeToTheUnshardedTablesAndPictureByteForByte) {
  const std::vector<std::string> plan = {"freespace-drive", "--trials", "1", "--max-time", "5"};
  ASSERT_EQ(experiment(plan, "whole"), 0) << err_;
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    std::vector<std::string> shard = plan;
    shard.insert(shard.end(), {"--shard", std::to_string(i) + "/3"});
    const std::string dir = "shard" + std::to_string(i);
    ASSERT_EQ(experiment(shard, dir), 0) << err_;
    EXPECT_TRUE(
        fs::exists(dir_ / dir / ("freespace-drive.shard-" + std::to_string(i) + "-of-3.txt")));
    EXPECT_FALSE(fs::exists(dir_ / dir / "freespace-drive.md")) << "a shard writes no tables";
    shards.push_back(dir);
  }
  ASSERT_EQ(merge(shards, "merged"), 0) << err_;
  for (const char* name : {"freespace-drive.md", "freespace-drive.csv",
                           "freespace-drive-trials.csv", "freespace-drive-seed1.png"}) {
    const std::string whole = readText(dir_ / "whole" / name);
    EXPECT_FALSE(whole.empty()) << name;
    EXPECT_TRUE(readText(dir_ / "merged" / name) == whole) << name << " differs";
  }
  // The wall-clock times are apart from the tables: a line a trial (4 routes
  // x 3 robots) and the header.
  for (const char* run : {"whole", "merged"}) {
    const std::string timings = readText(dir_ / run / "freespace-drive-timings.csv");
    EXPECT_EQ(std::count(timings.begin(), timings.end(), '\n'), 13) << run;
    EXPECT_EQ(readText(dir_ / run / "freespace-drive.md").find("wall per"), std::string::npos);
  }

  // A malformed record: refused, naming the shard file and the line.
  const fs::path file = dir_ / "shard2" / "freespace-drive.shard-2-of-3.txt";
  const std::string good = readText(file);
  std::string bad = good;
  const size_t at = bad.find("\ttime_s=");
  ASSERT_NE(at, std::string::npos);
  bad.insert(at + 8, "x");
  writeText(file, bad);
  EXPECT_EQ(merge(shards, "bad"), 1);
  EXPECT_THAT(err_, HasSubstr("freespace-drive.shard-2-of-3.txt:13: field 'time_s'"));
  writeText(file, good);

  // A panel changed by one byte: refused by its CRC.
  fs::path panel;
  for (const auto& e : fs::directory_iterator(dir_ / "shard1"))
    if (e.path().extension() == ".ppm") panel = e.path();
  ASSERT_FALSE(panel.empty());
  std::string pixels = readText(panel);
  pixels[pixels.size() / 2] = static_cast<char>(pixels[pixels.size() / 2] ^ 1);
  writeText(panel, pixels);
  EXPECT_EQ(merge(shards, "bad"), 1);
  EXPECT_THAT(err_, HasSubstr("not the file this shard wrote"));
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "freespace-drive.md"));
}

}  // namespace
}  // namespace autochroma
