// `autochroma-lab experiment camera-ablation` and `generalisation` end to end,
// on the cheapest setting: the lab only, two variants or one model, one
// trial, learning runs stopped after 20 robot seconds. Checks the tables'
// shape and what must hold of their numbers.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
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

size_t lines(const std::string& text) {
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The cells of the Markdown row that starts with `prefix`, trimmed; empty
// if there is no such row.
std::vector<std::string> row(const std::string& md, const std::string& prefix) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream cols(line.substr(1));
    for (std::string c; std::getline(cols, c, '|');) {
      const size_t b = c.find_first_not_of(' ');
      const size_t e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    return cells;
  }
  return {};
}

// The mean of a "mean ± sd" cell.
double mean(const std::string& cell) {
  return std::strtod(cell.c_str(), nullptr);
}

class ExperimentCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "experiment_cli_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // `autochroma-lab experiment ARGS --worlds ... --out DIR/OUT_NAME`; returns
  // the exit code.
  int experiment(const std::vector<std::string>& args, const std::string& out_name = "out") {
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--worlds", std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds", "--out",
                           (dir_ / out_name).string()});
    return lab(all);
  }
  // `autochroma-lab experiment ARGS`.
  int lab(const std::vector<std::string>& args) {
    std::string command = std::string("'") + AUTOCHROMA_LAB_BINARY + "' experiment";
    for (const std::string& a : args)
      command += " '" + a + "'";
    command += " >'" + (dir_ / "stdout").string() + "' 2>'" + (dir_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    err_ = readText(dir_ / "stderr");
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path out() const { return dir_ / "out"; }

  fs::path dir_;
  std::string err_;
};

TEST_F(ExperimentCli, CameraAblationGivesEachVariantARowAgainstAllOff) {
  ASSERT_EQ(experiment({"camera-ablation", "--only-worlds", "lab", "--variants", "blur,all_off",
                        "--trials", "1", "--max-time", "20"}),
            0)
      << err_;
  const std::string md = readText(out() / "camera-ablation.md");
  const std::vector<std::string> off = row(md, "| lab | all_off |");
  const std::vector<std::string> blur = row(md, "| lab | blur |");
  // world, camera, accuracy, Δ, ground truth, Δ, colours, planning, runs ok.
  ASSERT_EQ(off.size(), 9u) << md;
  ASSERT_EQ(blur.size(), 9u) << md;
  EXPECT_LT(md.find("| lab | all_off |"), md.find("| lab | blur |")) << "the known order";
  EXPECT_EQ(off[3], "+0.00");
  EXPECT_EQ(off[5], "+0.00");
  EXPECT_EQ(off[8], "1/1");
  EXPECT_EQ(blur[8], "1/1");
  for (const auto* r : {&off, &blur}) {
    EXPECT_GE(mean((*r)[2]), 0.0);
    EXPECT_LE(mean((*r)[2]), 100.0);
    EXPECT_LE(mean((*r)[4]), 100.0);
    EXPECT_THAT((*r)[6], HasSubstr("/9"));  // the lab has nine colours
  }
  // Ground-truth labels on an ideal camera separate the lab's colours.
  EXPECT_GT(mean(off[4]), 95.0) << md;
  // Δ is the difference of the two rows' means.
  EXPECT_NEAR(std::strtod(blur[3].c_str(), nullptr), mean(blur[2]) - mean(off[2]), 0.011);
  EXPECT_EQ(lines(readText(out() / "camera-ablation.csv")), 3u);
  EXPECT_EQ(lines(readText(out() / "camera-ablation-runs.csv")), 3u);
}

TEST_F(ExperimentCli, CameraAblationRefusesAnUnknownVariant) {
  EXPECT_EQ(experiment({"camera-ablation", "--variants", "fog", "--trials", "1"}), 2);
  EXPECT_THAT(err_, HasSubstr("--variants: 'fog'"));
  EXPECT_FALSE(fs::exists(out() / "camera-ablation.md"));
}

TEST_F(ExperimentCli, GeneralisationScoresUnderEveryLightAndDimmerLightCostsTheHistogram) {
  ASSERT_EQ(experiment({"generalisation", "--only-worlds", "lab", "--models", "allhist", "--trials",
                        "1", "--max-time", "20"}),
            0)
      << err_;
  const std::string md = readText(out() / "generalisation.md");
  const std::vector<std::string> same = row(md, "| lab | allhist | same |");
  const std::vector<std::string> dimmer = row(md, "| lab | allhist | dimmer |");
  ASSERT_EQ(same.size(), 8u) << md;
  ASSERT_EQ(dimmer.size(), 8u) << md;
  EXPECT_EQ(row(md, "| lab | allhist | warmer |").size(), 8u) << md;
  EXPECT_EQ(row(md, "| lab | allhist | dimmer+warmer |").size(), 8u) << md;
  EXPECT_EQ(same[4], "0.00");
  EXPECT_EQ(same[6], "0.00");
  EXPECT_EQ(same[7], "1/1");
  // The ground-truth map is a histogram of the learning light's pixels: a
  // 40 % dimmer world moves them off its cells.
  EXPECT_LE(mean(dimmer[5]), mean(same[5])) << md;
  EXPECT_NEAR(std::strtod(dimmer[6].c_str(), nullptr), mean(same[5]) - mean(dimmer[5]), 0.011);
  EXPECT_EQ(lines(readText(out() / "generalisation.csv")), 5u);
  const std::string runs = readText(out() / "generalisation-runs.csv");
  EXPECT_EQ(lines(runs), 2u);
  EXPECT_THAT(runs, HasSubstr("accuracy_dimmer+warmer,gt_accuracy_dimmer+warmer"));
}

// Issue 29: the same plan run whole, and as three shards in three
// directories (three machines) merged, gives the same tables byte for byte.
TEST_F(ExperimentCli, Table1InThreeShardsMergesToTheUnshardedTablesByteForByte) {
  // 8 robot seconds: one colour learnt, a cheap but not an empty table.
  const std::vector<std::string> plan = {
      "table1", "--only-worlds", "lab", "--models", "allgauss", "--trials", "3", "--max-time", "8"};
  ASSERT_EQ(experiment(plan, "whole"), 0) << err_;
  std::vector<std::string> merge = {"merge"};
  for (int i = 1; i <= 3; ++i) {
    std::vector<std::string> shard = plan;
    shard.insert(shard.end(), {"--shard", std::to_string(i) + "/3", "--jobs", "1"});
    const std::string dir = "shard" + std::to_string(i);
    ASSERT_EQ(experiment(shard, dir), 0) << err_;
    EXPECT_TRUE(fs::exists(dir_ / dir / ("table1.shard-" + std::to_string(i) + "-of-3.txt")));
    EXPECT_FALSE(fs::exists(dir_ / dir / "table1.md")) << "a shard writes no tables";
    merge.push_back((dir_ / dir).string());
  }
  // Two of the three: refused, naming the missing one.
  std::vector<std::string> two(merge.begin(), merge.end() - 1);
  two.insert(two.end(), {"--out", (dir_ / "partial").string()});
  EXPECT_EQ(lab(two), 1);
  EXPECT_THAT(err_, HasSubstr("shard 3/3 of table1 is missing"));
  EXPECT_FALSE(fs::exists(dir_ / "partial" / "table1.md"));

  merge.insert(merge.end(), {"--out", (dir_ / "merged").string()});
  ASSERT_EQ(lab(merge), 0) << err_;
  for (const char* name : {"table1.md", "table1.csv", "table1-runs.csv"}) {
    const std::string whole = readText(dir_ / "whole" / name);
    EXPECT_FALSE(whole.empty()) << name;
    EXPECT_EQ(readText(dir_ / "merged" / name), whole) << name;
  }
  EXPECT_EQ(lines(readText(dir_ / "whole" / "table1-runs.csv")), 4u);
  // The wall-clock times are apart: one line a trial in each.
  EXPECT_EQ(lines(readText(dir_ / "merged" / "table1-timings.csv")), 4u);
  EXPECT_EQ(lines(readText(dir_ / "whole" / "table1-timings.csv")), 4u);
}

// Every experiment has shards now (freespace-drive's are
// experiment_drive_cli_test.cpp's); a bad spec is still refused.
TEST_F(ExperimentCli, ABadShardSpecIsRefused) {
  EXPECT_EQ(experiment({"table1", "--shard", "4/3"}), 2);
  EXPECT_THAT(err_, HasSubstr("--shard: '4/3' is not I/N"));
}

}  // namespace
}  // namespace autochroma
