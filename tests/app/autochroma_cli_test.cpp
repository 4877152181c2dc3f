// The `autochroma` executable end to end: vision-demo learns and reports,
// segment reads what vision-demo wrote, and bad command lines and bad files
// fail with the exit code and the message a user needs.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "vision/color_map.hpp"
#include "vision/color_map_file.hpp"

#ifndef AUTOCHROMA_BINARY
#error "AUTOCHROMA_BINARY must name the autochroma executable"
#endif

namespace autochroma {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

// Width and height from a PNG's IHDR chunk (big-endian at offsets 16 and 20).
std::pair<uint32_t, uint32_t> pngSize(const fs::path& path) {
  const std::string bytes = readText(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&bytes](size_t at) {
    uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k)
      v = (v << 8) | static_cast<uint8_t>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

// The number after "key": in JSON text, or NaN if the key is absent.
double numberField(const std::string& json, const std::string& key) {
  const std::string needle = std::string("\"").append(key).append("\":");
  const size_t at = json.find(needle);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + needle.size(), nullptr);
}

size_t countOf(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

// The "kind" of the colour object whose "name" is `name`, or "" if none.
std::string kindOf(const std::string& json, const std::string& name) {
  const size_t at = json.find(std::string("\"name\":\"").append(name).append("\""));
  if (at == std::string::npos) return "";
  const size_t end = json.find('}', at);
  const std::string needle = "\"kind\":\"";
  const size_t k = json.find(needle, at);
  if (k == std::string::npos || k > end) return "";
  const size_t v = k + needle.size();
  return json.substr(v, json.find('"', v) - v);
}

class AutochromaCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "autochroma_cli_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }

  void TearDown() override {
    if (dir_.empty()) return;
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  // Runs `autochroma ARGS` in the temporary directory (so default output
  // directories land there too), capturing stdout and stderr in files.
  RunResult run(const std::vector<std::string>& args) const {
    return runBinary(binaryFor(args), args);
  }
  // The research tools are in autochroma-lab, the rest in the firmware.
  static const char* binaryFor(const std::vector<std::string>& args) {
    if (!args.empty() &&
        (args[0] == "vision-demo" || args[0] == "render" || args[0] == "experiment"))
      return AUTOCHROMA_LAB_BINARY;
    return AUTOCHROMA_BINARY;
  }
  RunResult runBinary(const char* binary, const std::vector<std::string>& args) const {
    std::string command = std::string("cd ").append(quote(dir_.string())).append(" && ");
    command.append(quote(binary));
    for (const std::string& a : args)
      command.append(" ").append(quote(a));
    command.append(" >").append(quote(path("stdout.txt").string()));
    command.append(" 2>").append(quote(path("stderr.txt").string()));
    const int status = std::system(command.c_str());
    RunResult r;
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = readText(path("stdout.txt"));
    r.err = readText(path("stderr.txt"));
    return r;
  }

  // A small valid colour map file (4 bits a channel, two colours, a few cells).
  fs::path writeSmallMap(const std::string& name) const {
    vision::ColorMap map(vision::Quantizer{{4, 4, 4}}, {"green", "white"});
    map.mutableCells()[map.quantizer().index(vision::Color3{{100, 90, 80}})] = 0;
    map.mutableCells()[map.quantizer().index(vision::Color3{{240, 128, 128}})] = 1;
    const fs::path p = path(name);
    const auto saved = vision::saveColorMap(map, p.string());
    EXPECT_TRUE(saved) << saved.error();
    return p;
  }

  fs::path dir_;
};

std::string describe(const RunResult& r) {
  std::ostringstream s;
  s << "exit " << r.exit_code << "\n--- stdout\n" << r.out << "--- stderr\n" << r.err;
  return s.str();
}

TEST_F(AutochromaCli, VisionDemoReportsThenSegmentReadsItsPicture) {
  const fs::path out = path("demo");
  const RunResult demo = run({"vision-demo", "--out", out.string()});
  ASSERT_EQ(demo.exit_code, 0) << describe(demo);
  for (const char* name :
       {"colormap.bin", "report.json", "report.md", "segmented.png", "colormap-slices.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_GT(fs::file_size(out / name), 0U) << name;
  }

  const std::string json = readText(out / "report.json");
  EXPECT_THAT(json, StartsWith("{\"command\":\"vision-demo\""));
  EXPECT_THAT(json, HasSubstr("\"model\":\"gausshist\""));
  EXPECT_GE(numberField(json, "accuracy"), 0.95) << json;
  EXPECT_LE(numberField(json, "accuracy"), 1.0) << json;
  EXPECT_THAT(json, HasSubstr("\"colormap_round_trip\":true"));
  EXPECT_EQ(countOf(json, "\"kind\":"), 9U) << json;
  // The hybrid chooses per colour: the carpet, lit unevenly, is no Gaussian;
  // most of the uniform colours are.
  EXPECT_EQ(kindOf(json, "green"), "histogram") << json;
  EXPECT_GE(countOf(json, "\"kind\":\"gaussian\""), 5U) << json;
  EXPECT_EQ(countOf(json, "\"kind\":\"gaussian\"") + countOf(json, "\"kind\":\"histogram\""), 9U);
  EXPECT_THAT(readText(out / "report.md"), HasSubstr("| green | histogram |"));

  // The picture is the unseen view beside its segmentation, 208 x 160 each,
  // captioned, under a title and over a legend.
  const auto [demo_w, demo_h] = pngSize(out / "segmented.png");
  EXPECT_GT(demo_w, 2U * 208U + 4U);
  EXPECT_GT(demo_h, 160U + 40U);

  // segment reads the map and any PNG; the demo's own picture will do.
  const fs::path out2 = path("seg");
  const RunResult seg = run({"segment", "--map", (out / "colormap.bin").string(),
                             (out / "segmented.png").string(), "--out", out2.string()});
  ASSERT_EQ(seg.exit_code, 0) << describe(seg);
  EXPECT_TRUE(fs::is_regular_file(out2 / "report.json"));
  EXPECT_TRUE(fs::is_regular_file(out2 / "report.md"));
  ASSERT_TRUE(fs::is_regular_file(out2 / "segmented-segmented.png"));
  const auto [seg_w, seg_h] = pngSize(out2 / "segmented-segmented.png");
  EXPECT_GT(seg_w, 2 * demo_w + 4);  // the picture beside its segmentation, labelled
  EXPECT_GT(seg_h, demo_h);
  const std::string seg_json = readText(out2 / "report.json");
  EXPECT_THAT(seg_json, HasSubstr("\"command\":\"segment\""));
  EXPECT_THAT(
      seg_json,
      HasSubstr(std::string("\"image\":\"").append((out / "segmented.png").string()).append("\"")));
  EXPECT_EQ(numberField(seg_json, "width"), demo_w);
  EXPECT_EQ(numberField(seg_json, "height"), demo_h);
  EXPECT_EQ(countOf(seg_json, "\"fraction\":"), 9U) << seg_json;
  EXPECT_THAT(seg_json, HasSubstr("\"failures\":0"));
}

TEST_F(AutochromaCli, VisionDemoAllGaussLearnsNoHistograms) {
  const fs::path out = path("demo");
  const RunResult r = run({"vision-demo", "--model", "allgauss", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string json = readText(out / "report.json");
  EXPECT_THAT(json, HasSubstr("\"model\":\"allgauss\""));
  EXPECT_EQ(countOf(json, "\"kind\":\"gaussian\""), 9U) << json;
  EXPECT_EQ(countOf(json, "\"kind\":\"histogram\""), 0U) << json;
}

TEST_F(AutochromaCli, VisionDemoAllHistLearnsNoGaussians) {
  const fs::path out = path("demo");
  const RunResult r = run({"vision-demo", "--model=allhist", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const std::string json = readText(out / "report.json");
  EXPECT_THAT(json, HasSubstr("\"model\":\"allhist\""));
  EXPECT_EQ(countOf(json, "\"kind\":\"histogram\""), 9U) << json;
  EXPECT_EQ(countOf(json, "\"kind\":\"gaussian\""), 0U) << json;
}

TEST_F(AutochromaCli, NoCommandPrintsUsageAndExits2) {
  const RunResult r = run({});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("usage: autochroma"));
}

TEST_F(AutochromaCli, UnknownCommandExits2AndNamesIt) {
  const RunResult r = run({"segmnet", "--map", "x"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("unknown command 'segmnet'"));
  EXPECT_THAT(r.err, HasSubstr("usage:"));
}

TEST_F(AutochromaCli, HelpForEveryCommandExits0WithUsage) {
  struct Case {
    std::vector<std::string> args;
    std::string mentions;
  };
  const std::vector<Case> cases{{{"--help"}, "run"},
                                {{"-h"}, "segment"},
                                {{"run", "--help"}, "--hal NAME"},
                                {{"freespace", "--help"}, "--world"},
                                {{"experiment", "--help"}, "table2"},
                                {{"render", "--help"}, "--world"},
                                {{"vision-demo", "--help"}, "--model gausshist|allgauss|allhist"},
                                {{"segment", "--help"}, "--map FILE IMAGE..."}};
  for (const Case& c : cases) {
    const RunResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 0) << c.args[0] << "\n" << describe(r);
    EXPECT_THAT(r.out, StartsWith("usage: autochroma")) << c.args[0];
    EXPECT_THAT(r.out, HasSubstr(c.mentions)) << c.args[0];
    EXPECT_EQ(r.err, "") << c.args[0];
  }
  // --help does nothing else: no default output directory appears.
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(AutochromaCli, VisionDemoRejectsBogusModel) {
  const RunResult r = run({"vision-demo", "--model", "bogus", "--out", path("demo").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--model"));
  EXPECT_THAT(r.err, HasSubstr("bogus"));
  EXPECT_FALSE(fs::exists(path("demo")));
}

TEST_F(AutochromaCli, VisionDemoRejectsNonIntegerSeed) {
  const RunResult r = run({"vision-demo", "--seed", "12x", "--out", path("demo").string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("--seed: '12x' is not an integer"));
  EXPECT_FALSE(fs::exists(path("demo")));
}

TEST_F(AutochromaCli, VisionDemoRejectsSigmaGateOutOfRange) {
  for (const char* gate : {"0", "11"}) {
    const RunResult r = run({"vision-demo", "--sigma-gate", gate, "--out", path("demo").string()});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("--sigma-gate")) << gate;
  }
}

TEST_F(AutochromaCli, VisionDemoRejectsUnknownOptionAndStrayArgument) {
  const RunResult unknown = run({"vision-demo", "--seeed", "3"});
  EXPECT_EQ(unknown.exit_code, 2) << describe(unknown);
  EXPECT_THAT(unknown.err, HasSubstr("unknown option --seeed"));
  const RunResult stray = run({"vision-demo", "extra"});
  EXPECT_EQ(stray.exit_code, 2) << describe(stray);
  EXPECT_THAT(stray.err, HasSubstr("'extra'"));
}

TEST_F(AutochromaCli, SegmentNeedsMapAndImage) {
  const fs::path map = writeSmallMap("map.bin");
  const RunResult no_image = run({"segment", "--map", map.string()});
  EXPECT_EQ(no_image.exit_code, 2) << describe(no_image);
  EXPECT_THAT(no_image.err, HasSubstr("--map FILE and at least one IMAGE"));
  const RunResult no_map = run({"segment", "a.png"});
  EXPECT_EQ(no_map.exit_code, 2) << describe(no_map);
  const RunResult no_value = run({"segment", "a.png", "--map"});
  EXPECT_EQ(no_value.exit_code, 2) << describe(no_value);
  EXPECT_THAT(no_value.err, HasSubstr("--map needs a value"));
}

TEST_F(AutochromaCli, SegmentReportsMissingMapByPath) {
  const std::string missing = path("nonexistent/colormap.bin").string();
  const RunResult r = run({"segment", "--map", missing, "image.png", "--out", path("o").string()});
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(missing));
}

TEST_F(AutochromaCli, SegmentReportsTruncatedMap) {
  const std::string whole = readText(writeSmallMap("whole.bin"));
  ASSERT_GT(whole.size(), 100U);
  const fs::path cut = path("colormap.bin");
  writeBytes(cut, whole.substr(0, 100));
  writeBytes(path("image.png"), "not read: the map fails first");
  const RunResult r = run(
      {"segment", "--map", cut.string(), path("image.png").string(), "--out", path("o").string()});
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("truncated"));
  EXPECT_THAT(r.err, HasSubstr(cut.string()));
}

TEST_F(AutochromaCli, SegmentReportsUndecodableImageByName) {
  const fs::path map = writeSmallMap("map.bin");
  const fs::path garbage = path("x.png");
  writeBytes(garbage, "\x89PNG garbage, not an image \x01\x02\x03\xff");
  const fs::path out = path("o");
  const RunResult r =
      run({"segment", "--map", map.string(), garbage.string(), "--out", out.string()});
  EXPECT_NE(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.err, HasSubstr(garbage.string()));
  // The report still says what happened.
  EXPECT_THAT(readText(out / "report.json"), HasSubstr("\"failures\":1"));
  EXPECT_FALSE(fs::exists(out / "x-segmented.png"));
}

TEST_F(AutochromaCli, SegmentRejectsBadMinArea) {
  const fs::path map = writeSmallMap("map.bin");
  for (const char* area : {"0", "ten"}) {
    const RunResult r = run({"segment", "--map", map.string(), "a.png", "--min-area", area});
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr("--min-area")) << area;
    EXPECT_THAT(r.err, Not(HasSubstr("a.png"))) << area;
  }
}

TEST_F(AutochromaCli, TheLabHoldsTheResearchToolsAndTheFirmwareDoesNot) {
  const RunResult lab = runBinary(AUTOCHROMA_LAB_BINARY, {"--help"});
  EXPECT_EQ(lab.exit_code, 0) << describe(lab);
  EXPECT_THAT(lab.out, StartsWith("usage: autochroma-lab"));
  for (const char* tool : {"experiment", "render", "vision-demo"}) {
    EXPECT_THAT(lab.out, HasSubstr(tool));
    const RunResult r = runBinary(AUTOCHROMA_BINARY, {tool, "--help"});
    EXPECT_EQ(r.exit_code, 2) << tool << "\n" << describe(r);
    EXPECT_THAT(r.err, HasSubstr(std::string("unknown command '") + tool + "'"));
  }
}

TEST_F(AutochromaCli, AnExperimentWhoseTrialsAllFailExitsNonZeroAndWritesNoTable) {
  fs::create_directories(path("worlds"));
  const RunResult r = run({"experiment", "table1", "--trials", "1", "--worlds",
                           path("worlds").string(), "--out", path("x").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("9 of 9 trials failed"));
  EXPECT_THAT(r.err, HasSubstr("lab.textproto"));
  EXPECT_FALSE(fs::exists(path("x/table1.md")));
  EXPECT_FALSE(fs::exists(path("x/table1.csv")));
}

TEST_F(AutochromaCli, RunFindsTheWorldFromAnotherDirectory) {
  // The temporary directory has no worlds/; the run must still find the
  // repository's (here: above the build tree the binary is in).
  const RunResult r = run({"run", "--world", "worlds/lab.textproto", "--max-time", "1",
                           "--skip-localization", "--out", path("o").string()});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::is_regular_file(path("o/colormap.bin")));
  EXPECT_TRUE(fs::is_regular_file(path("o/report.json")));
}

TEST_F(AutochromaCli, TheFirmwareWithoutTheSimulatorRunsOnlyADescribedRobot) {
  const RunResult help = runBinary(AUTOCHROMA_NOSIM_BINARY, {"--help"});
  EXPECT_EQ(help.exit_code, 0) << describe(help);
  EXPECT_THAT(help.out, Not(HasSubstr("freespace")));
  const RunResult r =
      runBinary(AUTOCHROMA_NOSIM_BINARY,
                {"run", "--world", std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/lab.textproto"});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_THAT(r.err, HasSubstr("needs --robot FILE"));
  const RunResult sim =
      runBinary(AUTOCHROMA_NOSIM_BINARY, {"run", "--hal", "sim", "--world", "w.textproto"});
  EXPECT_EQ(sim.exit_code, 2) << describe(sim);
  // The simulated Aibo's description names devices this build cannot play.
  const RunResult aibo = runBinary(
      AUTOCHROMA_NOSIM_BINARY,
      {"run", "--robot", std::string(AUTOCHROMA_SOURCE_DIR) + "/robots/sim-ers7.textproto",
       "--world", std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/lab.textproto"});
  EXPECT_EQ(aibo.exit_code, 2) << describe(aibo);
  EXPECT_THAT(aibo.err, HasSubstr("no backend 'sim'"));
}

// `run --params F`: the operator's defaults (the package's
// /etc/autochroma/params.txt). A bad line is refused before the run starts,
// naming the file and line; without telemetry there is nothing to apply
// them to, and the run says so.
TEST_F(AutochromaCli, RunParamsAreCheckedBeforeTheRunAndNeedTelemetry) {
  std::ofstream(path("params.txt")) << "# defaults\nNO_SUCH_PARAM=3\n";
  const std::string world = std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/lab.textproto";
  const RunResult bad = run({"run", "--world", world, "--max-time", "1", "--skip-localization",
                             "--telemetry", "file:" + path("t.bin").string(), "--params",
                             path("params.txt").string(), "--out", path("o").string()});
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  EXPECT_THAT(bad.err, HasSubstr("params.txt:2: unknown parameter 'NO_SUCH_PARAM'"));
  EXPECT_FALSE(fs::exists(path("o/colormap.bin")));
  const RunResult alone = run({"run", "--world", world, "--params", path("params.txt").string(),
                               "--out", path("o").string()});
  EXPECT_EQ(alone.exit_code, 2) << describe(alone);
  EXPECT_THAT(alone.err, HasSubstr("--params: the parameters are the telemetry's"));
  std::ofstream(path("params.txt")) << "# defaults only\n";
  const RunResult ok = run({"run", "--world", world, "--max-time", "1", "--skip-localization",
                            "--telemetry", "file:" + path("t.bin").string(), "--params",
                            path("params.txt").string(), "--out", path("o").string()});
  EXPECT_EQ(ok.exit_code, 0) << describe(ok);
}

}  // namespace
}  // namespace autochroma
