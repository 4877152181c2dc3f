// `autochroma learn` and `autochroma segment --labels` end to end on small
// synthetic frames whose scores are known by construction, and every bad
// input failing with the exit code and a message naming the file, the option
// or the pixel.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "vision/image_io.hpp"
#include "vision/labelled_frames.hpp"

#ifndef AUTOCHROMA_BINARY
#error "AUTOCHROMA_BINARY must name the autochroma executable"
#endif

namespace autochroma {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The number after `"key":` following the first occurrence of `after`.
double numberAfter(const std::string& json, const std::string& after, const std::string& key) {
  const size_t from = json.find(after);
  if (from == std::string::npos) return std::nan("");
  const std::string needle = "\"" + key + "\":";
  const size_t at = json.find(needle, from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + needle.size(), nullptr);
}

constexpr uint8_t kBall = 1;
constexpr uint8_t kField = 0;
const vision::Color3 kOrange{{250, 120, 20}};
const vision::Color3 kGreen{{30, 150, 40}};

class LabelledCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "labelled_cli_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
    fs::create_directory(dir_ / "train");
    fs::create_directory(dir_ / "test");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // An 8 x 4 frame: the left quarter orange and labelled ball, the rest green
  // and labelled field; one pixel labelled 255 and one 3 (both ignored).
  // `swap` paints one ball pixel green and one field pixel orange.
  void writeFrame(const std::string& stem, bool swap) const {
    vision::RgbImage image(8, 4);
    std::vector<uint8_t> mask(32, kField);
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 8; ++x) {
        const bool ball = x < 2;
        bool orange = ball;
        if (swap && ((x == 0 && y == 0) || (x == 7 && y == 3))) orange = !orange;
        uint8_t* p = image.at(x, y);
        for (int k = 0; k < 3; ++k)
          p[k] = (orange ? kOrange : kGreen)[k];
        mask[static_cast<size_t>(y * 8 + x)] = ball ? kBall : kField;
      }
    }
    mask[5] = 255;
    mask[6] = 3;
    ASSERT_TRUE(vision::writePng(image, path(stem + ".png")));
    ASSERT_TRUE(vision::writeLabelMask(path(stem + "_mask.png"), 8, 4, mask));
  }

  RunResult run(const std::vector<std::string>& args) const {
    std::string command = "cd " + quote(dir_.string()) + " && " + quote(AUTOCHROMA_BINARY);
    for (const std::string& a : args)
      command += " " + quote(a);
    command += " >" + quote(path("stdout.txt")) + " 2>" + quote(path("stderr.txt"));
    const int status = std::system(command.c_str());
    RunResult r;
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = readText(path("stdout.txt"));
    r.err = readText(path("stderr.txt"));
    return r;
  }

  fs::path dir_;
};

std::string describe(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

TEST_F(LabelledCli, LearnThenSegmentScoresExactly) {
  writeFrame("train/a", false);
  writeFrame("train/b", false);
  writeFrame("test/c", true);
  const RunResult learnt = run({"learn", "--frames", path("train"), "--out", path("map")});
  ASSERT_EQ(learnt.exit_code, 0) << describe(learnt);
  for (const char* f : {"colormap.bin", "models.textproto", "report.json", "report.md"})
    EXPECT_TRUE(fs::exists(dir_ / "map" / f)) << f;
  const std::string report = readText(dir_ / "map" / "report.json");
  // 8 ball pixels a frame; the two ignored pixels are in the field.
  EXPECT_DOUBLE_EQ(numberAfter(report, "\"name\":\"ball\"", "samples"), 16.0);
  EXPECT_DOUBLE_EQ(numberAfter(report, "\"name\":\"background\"", "samples"), 44.0);
  EXPECT_THAT(report, HasSubstr("\"kind\":\"gaussian\""));
  EXPECT_THAT(readText(dir_ / "map" / "models.textproto"), HasSubstr("name: \"ball\""));

  const RunResult seg = run({"segment", "--map", path("map/colormap.bin"), "--labels", path("test"),
                             "--out", path("seg"), path("test/c.png")});
  ASSERT_EQ(seg.exit_code, 0) << describe(seg);
  const std::string scores = readText(dir_ / "seg" / "report.json");
  const std::string pooled = scores.substr(scores.find("\"pooled\""));
  // Ball: 8 labelled, one painted green (FN); one field pixel painted orange (FP).
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"ball\"", "tp"), 7.0);
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"ball\"", "fp"), 1.0);
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"ball\"", "fn"), 1.0);
  EXPECT_NEAR(numberAfter(pooled, "\"name\":\"ball\"", "f"), 7.0 / 8.0, 1e-9);
  // Field: 24 labelled, 2 ignored; 21 right, 1 taken by the ball.
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"background\"", "tp"), 21.0);
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"background\"", "fn"), 1.0);
  EXPECT_DOUBLE_EQ(numberAfter(pooled, "\"name\":\"background\"", "fp"), 1.0);
  EXPECT_TRUE(fs::exists(dir_ / "seg" / "c-ball-overlay.png"));
  EXPECT_FALSE(fs::exists(dir_ / "seg" / "c-background-overlay.png"));
  EXPECT_THAT(readText(dir_ / "seg" / "report.md"), HasSubstr("| ball | 7 | 1 | 1 | 0.875 |"));
  const auto overlay = vision::readImageAsFrame(path("seg/c-ball-overlay.png"));
  ASSERT_TRUE(overlay) << overlay.error();
  EXPECT_GT(overlay.value().width_px, 8);  // the 8-px frame, labelled
}

TEST_F(LabelledCli, LeaveOneOutOfCleanFramesIsPerfect) {
  writeFrame("train/a", false);
  writeFrame("train/b", false);
  writeFrame("train/c", false);
  const RunResult r =
      run({"learn", "--frames", path("train"), "--leave-one-out", "--out", path("loo")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.out, HasSubstr("map P 1.000 R 1.000 F 1.000"));
  const std::string report = readText(dir_ / "loo" / "report.json");
  EXPECT_DOUBLE_EQ(numberAfter(report, "\"map\":[", "tp"), 66.0);  // background, 22 x 3
  EXPECT_THAT(readText(dir_ / "loo" / "report.md"), HasSubstr("smoothed 32^3 histogram | ball"));
}

TEST_F(LabelledCli, LearnRejectsBadOptions) {
  writeFrame("train/a", false);
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"learn"}, "needs --frames DIR"},
      {{"learn", "--frames", "train", "extra"}, "needs --frames DIR"},
      {{"learn", "--frames", "train", "--classes", "1=ball,x"}, "--classes: item 2 'x'"},
      {{"learn", "--frames", "train", "--priors", "flat"}, "--priors 'flat'"},
      {{"learn", "--frames", "train", "--histogram-coverage", "0"}, "--histogram-coverage"},
      {{"learn", "--frames", "train", "--sigma-gate", "0"}, "--sigma-gate"},
      {{"learn", "--frames", "train", "--model", "gauss"}, "--model"},
      {{"learn", "--frames", "train", "--leave-one-out"}, "at least two frames"},
  };
  for (const auto& [args, message] : cases) {
    const RunResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr(message)) << describe(r);
  }
}

TEST_F(LabelledCli, LearnNamesTheFileAtFault) {
  writeFrame("train/a", false);
  fs::remove(dir_ / "train" / "a_mask.png");
  RunResult r = run({"learn", "--frames", path("train")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(path("train/a.png") + ": has no label mask"));

  writeFrame("train/a", false);
  ASSERT_TRUE(vision::writeLabelMask(path("train/a_mask.png"), 4, 8, std::vector<uint8_t>(32, 0)));
  r = run({"learn", "--frames", path("train")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("is 4 x 8, but its image is 8 x 4"));

  std::vector<uint8_t> mask(32, 0);
  mask[9] = 9;  // (1, 1)
  ASSERT_TRUE(vision::writeLabelMask(path("train/a_mask.png"), 8, 4, mask));
  r = run({"learn", "--frames", path("train")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(path("train/a_mask.png") + ": pixel (1, 1) has label value 9"));

  std::ofstream(path("train/a.png"), std::ios::trunc) << "garbage";
  r = run({"learn", "--frames", path("train")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(path("train/a.png")));
}

TEST_F(LabelledCli, SegmentWithLabelsCountsAMissingMaskAsAFailure) {
  writeFrame("train/a", false);
  writeFrame("train/b", false);
  ASSERT_EQ(run({"learn", "--frames", path("train"), "--out", path("map")}).exit_code, 0);
  writeFrame("test/c", true);
  fs::remove(dir_ / "test" / "c_mask.png");
  const RunResult r = run({"segment", "--map", path("map/colormap.bin"), "--labels", path("test"),
                           "--out", path("seg"), path("test/c.png")});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("c_mask.png"));
  EXPECT_THAT(readText(dir_ / "seg" / "report.json"), HasSubstr("\"failures\":1"));

  const RunResult bad = run({"segment", "--map", path("map/colormap.bin"), "--labels", path("test"),
                             "--classes", "1=", path("test/c.png")});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  EXPECT_THAT(bad.err, HasSubstr("--classes: item 1"));

  const RunResult stray = run(
      {"segment", "--map", path("map/colormap.bin"), "--classes", "1=ball", path("test/c.png")});
  EXPECT_EQ(stray.exit_code, 2) << describe(stray);
  EXPECT_THAT(stray.err, HasSubstr("need --labels"));
}

}  // namespace
}  // namespace autochroma
