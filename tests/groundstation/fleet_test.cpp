// Many robots on one ground station (issue 29): three simulated robots
// (`autochroma run --sysid 1/2/3`) stream at once, each over its own pty at
// 57600 baud and paced by the wall clock, to one `autochroma-gs --headless`
// with three links. Each vehicle's final models must be its own run's
// report.json; a pause sent to vehicle 2 (on the ground station's stdin) must
// be acknowledged by vehicle 2 alone and pause robot 2 alone; and every
// vehicle's state must stay current: no wait of 1 s or more between two
// HEARTBEATs or Status messages of a robot while it runs (the issue's
// target), beyond the robot's own longest loop cycle.
// Waiting is bounded (poll with deadlines), never sleeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <regex>

#include "child_process.hpp"
#include "process_test_support.hpp"

namespace autochroma::groundstation::testing {
namespace {

constexpr int kRobots = 3;

// The target is the release build's. A sanitizer build runs the robots two
// to three times slower, and its bound says only that the state stays live.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kMaxGapS = 2.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double kMaxGapS = 2.0;
#else
constexpr double kMaxGapS = 1.0;
#endif
#else
constexpr double kMaxGapS = 1.0;
#endif

std::string field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\":\"?([^,\"}]+)");
  std::smatch m;
  return std::regex_search(json, m, pattern) ? m[1].str() : std::string();
}

bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

void expectModelsMatchReport(const std::string& final_state, const std::string& report, int sysid) {
  const auto got = colorsIn(final_state);
  const auto want = colorsIn(report);
  ASSERT_EQ(want.size(), 3u) << report;
  ASSERT_EQ(got.size(), want.size()) << "vehicle " << sysid << ": " << final_state;
  for (const auto& [name, w] : want) {
    ASSERT_TRUE(got.count(name)) << name;
    const ColorFacts& g = got.at(name);
    EXPECT_EQ(g.valid, w.valid) << "vehicle " << sysid << " " << name;
    EXPECT_EQ(g.samples, w.samples) << "vehicle " << sysid << " " << name;
    EXPECT_EQ(g.attempts, w.attempts) << "vehicle " << sysid << " " << name;
    EXPECT_NEAR(g.p_value, w.p_value, 1e-9 * std::max(1.0, std::abs(w.p_value)))
        << "vehicle " << sysid << " " << name;
    if (w.valid) {
      EXPECT_EQ(g.model, w.model) << "vehicle " << sysid << " " << name;
    }
  }
}

// Per vehicle: when its state was last refreshed, and the longest wait.
struct Freshness {
  double last_t = -1;
  double max_gap_s = 0;
  int updates = 0;
};

TEST(Fleet, ThreeRobotsAt57600BaudEachKeepTheirOwnStateAndACommandReachesOnlyItsRobot) {
  const std::string dir = tempDir("fleet");
  const std::string world = writeSmallWorld(dir);
  ChildProcess gs({AUTOCHROMA_GS_BINARY, "pty", "pty", "pty", "--headless", "--stdin",
                   "--exit-idle", "3", "--exit-after", "120"},
                  dir + "/gs.err", true);
  ASSERT_TRUE(gs.started());
  std::vector<std::string> ptys;
  for (int i = 0; i < kRobots; ++i) {
    const auto link = gs.readLine(30);
    ASSERT_TRUE(link) << readFile(dir + "/gs.err");
    ASSERT_TRUE(has(*link, "\"msg\":\"LINK\"")) << *link;
    ptys.push_back(field(*link, "pty"));
    ASSERT_FALSE(ptys.back().empty()) << *link;
  }
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (int i = 0; i < kRobots; ++i) {
    const std::string id = std::to_string(i + 1);
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{
            AUTOCHROMA_BINARY, "run", "--sysid", id, "--world", world, "--max-time", "14",
            "--realtime", "--skip-localization", "--out", dir + "/out" + id, "--telemetry",
            "pty:" + ptys[static_cast<size_t>(i)], "--telemetry-baud", "57600"},
        dir + "/fw" + id + ".err"));
  }

  std::map<int, Freshness> fresh;
  std::map<int, std::string> finals;
  std::map<int, int> acks;
  bool pause_sent = false;
  std::string ack_line;
  while (auto line = gs.readLine(90)) {
    const std::string msg = field(*line, "msg");
    const int sysid = std::atoi(field(*line, "sysid").c_str());
    if (msg == "FINAL_STATE") {
      finals[sysid] = *line;
      continue;
    }
    if (msg == "HEARTBEAT" || msg == "STATUS") {
      Freshness& f = fresh[sysid];
      const double t = std::stod(field(*line, "t"));
      if (f.last_t >= 0) f.max_gap_s = std::max(f.max_gap_s, t - f.last_t);
      f.last_t = t;
      ++f.updates;
    }
    if (msg == "COMMAND_ACK") {
      ++acks[sysid];
      ack_line = *line;
    }
    // Once every robot is learning, pause the second one.
    if (!pause_sent && msg == "STATUS" && fresh.size() == kRobots &&
        std::all_of(fresh.begin(), fresh.end(),
                    [](const auto& f) { return f.second.updates > 4; })) {
      ASSERT_TRUE(gs.writeLine("2 pause"));
      pause_sent = true;
    }
  }
  EXPECT_TRUE(pause_sent);
  for (int i = 0; i < kRobots; ++i)
    EXPECT_EQ(robots[static_cast<size_t>(i)]->wait(60), std::optional<int>(0))
        << readFile(dir + "/fw" + std::to_string(i + 1) + ".err");
  EXPECT_EQ(gs.wait(30), std::optional<int>(0)) << readFile(dir + "/gs.err");

  // The pause went to vehicle 2 only, and it answered.
  EXPECT_GE(acks[2], 1) << ack_line;  // more than one if a retry crossed the ACK
  EXPECT_EQ(acks.count(1) + acks.count(3), 0u);
  EXPECT_TRUE(has(ack_line, "\"result_name\":\"ACCEPTED\"")) << ack_line;
  for (int i = 0; i < kRobots; ++i) {
    std::string out;
    for (const std::string& l : robots[static_cast<size_t>(i)]->readAll(10))
      out += l + "\n";
    EXPECT_EQ(has(out, "Paused"), i == 1) << "robot " << i + 1 << ":\n" << out;
  }

  ASSERT_EQ(finals.size(), static_cast<size_t>(kRobots));
  double worst_s = 0;
  for (int id = 1; id <= kRobots; ++id) {
    SCOPED_TRACE("vehicle " + std::to_string(id));
    ASSERT_TRUE(finals.count(id));
    expectModelsMatchReport(finals[id],
                            readFile(dir + "/out" + std::to_string(id) + "/report.json"), id);
    const Freshness& f = fresh[id];
    EXPECT_GT(f.updates, 10);
    // A status due while the robot's loop is busy in one long cycle (the
    // colour map being rebuilt: 0.2 s on an idle machine, more under load)
    // goes out after it: that wait is the robot's, and the robot reports its
    // longest cycle. What is left is the link's and the ground station's.
    const double robot_stall_s = std::stod(field(finals[id], "work_max_ms")) * 1e-3;
    const double gs_gap = std::stod(field(finals[id], "max_update_gap_s"));
    EXPECT_LT(f.max_gap_s - robot_stall_s, kMaxGapS) << "vehicle " << id << "'s state went stale";
    EXPECT_LT(gs_gap - robot_stall_s, kMaxGapS);
    worst_s = std::max({worst_s, f.max_gap_s, gs_gap});
    std::printf(
        "vehicle %d: %d state updates, longest gap %.3f s (ground station's own: %.3f s), robot's "
        "longest loop cycle %.3f s\n",
        id, f.updates, f.max_gap_s, gs_gap, robot_stall_s);
  }
  ::testing::Test::RecordProperty("max_state_gap_s", std::to_string(worst_s));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing

namespace autochroma::groundstation::testing {
namespace {

TEST(Fleet, ASystemIdOutside1To254IsRefusedWithOneLine) {
  const std::string dir = tempDir("sysid_args");
  const std::string world = writeSmallWorld(dir);
  for (const char* id : {"0", "255", "x"}) {
    ChildProcess p({AUTOCHROMA_BINARY, "run", "--world", world, "--sysid", id, "--telemetry",
                    "udp://127.0.0.1:9"},
                   dir + "/err");
    EXPECT_EQ(p.wait(30), std::optional<int>(2)) << id;
    const std::string err = readFile(dir + "/err");
    EXPECT_TRUE(has(err, "--sysid")) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
  ChildProcess gs({AUTOCHROMA_GS_BINARY, "--sysid", "300"}, dir + "/err");
  EXPECT_EQ(gs.wait(30), std::optional<int>(2));
  EXPECT_TRUE(has(readFile(dir + "/err"), "--sysid: '300' is not a system id in 1..255"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing
