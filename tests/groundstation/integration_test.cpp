// The real binaries together: `autochroma run` streams a short sim run of a
// small world to `autochroma-gs --headless`, over UDP on 127.0.0.1 and over a
// pty pair, and the colour models received must be those of the firmware's
// report.json. The UDP run is recorded; replaying the recording must reach
// the same final state. Waiting is bounded (poll with deadlines), never sleeps.
#include <gtest/gtest.h>

#include <cmath>

#include "child_process.hpp"
#include "process_test_support.hpp"

namespace autochroma::groundstation::testing {
namespace {

constexpr double kRunTimeout_s = 240.0;

std::vector<std::string> firmwareArgs(const std::string& dir, const std::string& url) {
  return {AUTOCHROMA_BINARY,     "run",   "--world",    writeSmallWorld(dir), "--max-time", "20",
          "--skip-localization", "--out", dir + "/out", "--telemetry",        url};
}

void expectModelsMatchReport(const std::string& final_state, const std::string& dir) {
  const auto got = colorsIn(final_state);
  const auto want = colorsIn(readFile(dir + "/out/report.json"));
  ASSERT_EQ(want.size(), 3u) << readFile(dir + "/out/report.json");
  ASSERT_EQ(got.size(), want.size()) << final_state;
  for (const auto& [name, w] : want) {
    ASSERT_TRUE(got.count(name)) << name;
    const ColorFacts& g = got.at(name);
    EXPECT_EQ(g.valid, w.valid) << name;
    EXPECT_EQ(g.samples, w.samples) << name;
    EXPECT_EQ(g.attempts, w.attempts) << name;
    // report.json prints 10 significant digits.
    EXPECT_NEAR(g.p_value, w.p_value, 1e-9 * std::max(1.0, std::abs(w.p_value))) << name;
    if (w.valid) {
      EXPECT_EQ(g.model, w.model) << name;
    }
  }
}

// Runs the gs headless on `gs_url`; `peer_url(link_line)` gives the firmware's URL.
std::string liveRun(const std::string& dir, const std::string& gs_url,
                    const std::function<std::string(const std::string&)>& peer_url,
                    const std::vector<std::string>& extra = {}) {
  std::vector<std::string> gs_args = {
      AUTOCHROMA_GS_BINARY, gs_url, "--headless", "--exit-idle", "3", "--exit-after", "200"};
  gs_args.insert(gs_args.end(), extra.begin(), extra.end());
  ChildProcess gs(gs_args, dir + "/gs.err");
  EXPECT_TRUE(gs.started());
  const auto link = gs.readLine(30);
  EXPECT_TRUE(link) << readFile(dir + "/gs.err");
  if (!link) return {};
  ChildProcess fw(firmwareArgs(dir, peer_url(*link)), dir + "/fw.err");
  const auto fw_exit = fw.wait(kRunTimeout_s);
  EXPECT_EQ(fw_exit, std::optional<int>(0)) << readFile(dir + "/fw.err");
  std::string final_state;
  for (const std::string& line : gs.readAll(60)) {
    if (line.find("\"msg\":\"FINAL_STATE\"") != std::string::npos) final_state = line;
  }
  EXPECT_EQ(gs.wait(30), std::optional<int>(0)) << readFile(dir + "/gs.err");
  return final_state;
}

std::string field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\":\"?([^,\"}]+)");
  std::smatch m;
  return std::regex_search(json, m, pattern) ? m[1].str() : std::string();
}

TEST(Integration, UdpRunModelsMatchTheReportAndTheReplayReachesTheSameState) {
  const std::string dir = tempDir("udp");
  const std::string tlog = dir + "/live.tlog";
  const std::string final_state =
      liveRun(dir, "udp-listen://127.0.0.1:0",
              [](const std::string& link) { return "udp://127.0.0.1:" + field(link, "port"); },
              {"--record", tlog, "--export", dir + "/pictures"});
  ASSERT_FALSE(final_state.empty());
  expectModelsMatchReport(final_state, dir);
  EXPECT_NE(final_state.find("\"state_path\":\"Done\""), std::string::npos) << final_state;
  EXPECT_TRUE(std::filesystem::exists(dir + "/pictures/thumbnail.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/pictures/colormap-slices.png"));

  ChildProcess replay({AUTOCHROMA_GS_BINARY, "replay:" + tlog, "--headless", "--speed", "10"},
                      dir + "/replay.err");
  std::string replayed;
  for (const std::string& line : replay.readAll(120)) {
    if (line.find("\"msg\":\"FINAL_STATE\"") != std::string::npos) replayed = line;
  }
  EXPECT_EQ(replay.wait(30), std::optional<int>(0)) << readFile(dir + "/replay.err");
  ASSERT_FALSE(replayed.empty());
  EXPECT_EQ(vehiclePart(replayed), vehiclePart(final_state));
  std::filesystem::remove_all(dir);
}

TEST(Integration, PtyRunModelsMatchTheReport) {
  const std::string dir = tempDir("pty");
  const std::string final_state =
      liveRun(dir, "pty", [](const std::string& link) { return "pty:" + field(link, "pty"); });
  ASSERT_FALSE(final_state.empty());
  expectModelsMatchReport(final_state, dir);
  std::filesystem::remove_all(dir);
}

TEST(Integration, BadArgumentsGiveOneLineAndANonZeroExit) {
  const std::string dir = tempDir("args");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{AUTOCHROMA_GS_BINARY, "--bogus"},
        {AUTOCHROMA_GS_BINARY, "tcp://x"},
        {AUTOCHROMA_GS_BINARY, "replay:/nonexistent.tlog", "--headless"},
        {AUTOCHROMA_GS_BINARY, "replay:x.tlog", "--speed", "20"},
        {AUTOCHROMA_GS_BINARY, "udp-listen://127.0.0.1:0", "--key-file", "/nonexistent"}}) {
    ChildProcess p(args, dir + "/err");
    const auto code = p.wait(30);
    ASSERT_TRUE(code);
    EXPECT_NE(*code, 0) << args[1];
    const std::string err = readFile(dir + "/err");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind("autochroma-gs: ", 0), 0u) << err;
  }
  ChildProcess help({AUTOCHROMA_GS_BINARY, "--help"}, dir + "/err");
  const auto text = help.readAll(30);
  EXPECT_EQ(help.wait(30), std::optional<int>(0));
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text[0].rfind("usage: autochroma-gs", 0), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing
