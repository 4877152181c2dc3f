// Forwarding (issue 29): `autochroma-gs --forward URL` relays frames both ways
// between the robots' links and each forward endpoint, by MAVLink routing
// (link::Router). A second ground station as the forward endpoint must see the
// same vehicle and state as the first; a command it sends must reach the robot
// through the first and its ACK come back to it (and not be taken by the first
// as its own); and two ground stations forwarding to each other over two links
// (a cycle) must not loop: every frame crosses each link a bounded number of
// times. Waiting is bounded (poll with deadlines), never sleeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>
#include <regex>

#include "child_process.hpp"
#include "process_test_support.hpp"

namespace autochroma::groundstation::testing {
namespace {

std::string field(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\":\"?([^,\"}]+)");
  std::smatch m;
  return std::regex_search(json, m, pattern) ? m[1].str() : std::string();
}

bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

// Paced by the wall clock when the test must act while it runs.
std::vector<std::string> robotArgs(const std::string& dir, const std::string& url, bool realtime) {
  std::vector<std::string> args = {AUTOCHROMA_BINARY,
                                   "run",
                                   "--sysid",
                                   "7",
                                   "--world",
                                   writeSmallWorld(dir),
                                   "--max-time",
                                   "8",
                                   "--skip-localization",
                                   "--out",
                                   dir + "/out",
                                   "--telemetry",
                                   url};
  if (realtime) args.push_back("--realtime");
  return args;
}

// The LINK lines a ground station prints first, one per URL.
std::vector<std::string> linkLines(ChildProcess& gs, size_t n) {
  std::vector<std::string> lines;
  while (lines.size() < n) {
    auto line = gs.readLine(30);
    if (!line || !has(*line, "\"msg\":\"LINK\"")) break;
    lines.push_back(*line);
  }
  return lines;
}

struct Seen {
  std::string final_state;  // of vehicle 7
  std::string router;
  std::vector<std::string> acks;
  int statuses = 0;
};

// Reads headless ground stations to their ends, all at once (a station
// whose stdout pipe fills stops relaying); `on_status` runs at each STATUS of
// vehicle 7.
struct Reader {
  ChildProcess* gs;
  std::function<void(int)> on_status;
  Seen seen;
};

void readToEnd(std::vector<Reader*> readers) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
  auto open = [&] {
    return std::any_of(readers.begin(), readers.end(), [](Reader* r) { return !r->gs->atEof(); });
  };
  while (open() && std::chrono::steady_clock::now() < deadline) {
    for (Reader* r : readers) {
      for (int i = 0; i < 200 && !r->gs->atEof(); ++i) {
        auto line = r->gs->readLine(0.01);
        if (!line) break;
        Seen& s = r->seen;
        const std::string msg = field(*line, "msg");
        if (msg == "FINAL_STATE" && field(*line, "sysid") == "7") s.final_state = *line;
        if (msg == "ROUTER") s.router = *line;
        if (msg == "COMMAND_ACK") s.acks.push_back(*line);
        if (msg == "STATUS" && field(*line, "sysid") == "7" && r->on_status)
          r->on_status(++s.statuses);
      }
    }
  }
}

TEST(Forward, ASecondGroundStationSeesTheSameVehicleAndCommandsItThroughTheFirst) {
  const std::string dir = tempDir("forward");
  ChildProcess second({AUTOCHROMA_GS_BINARY, "udp-listen://127.0.0.1:0", "--sysid", "250",
                       "--headless", "--stdin", "--exit-idle", "3", "--exit-after", "90"},
                      dir + "/second.err", true);
  const auto second_link = linkLines(second, 1);
  ASSERT_EQ(second_link.size(), 1u) << readFile(dir + "/second.err");
  ChildProcess first({AUTOCHROMA_GS_BINARY, "udp-listen://127.0.0.1:0", "--forward",
                      "udp://127.0.0.1:" + field(second_link[0], "port"), "--headless",
                      "--exit-idle", "3", "--exit-after", "90"},
                     dir + "/first.err");
  const auto first_links = linkLines(first, 2);
  ASSERT_EQ(first_links.size(), 2u) << readFile(dir + "/first.err");
  ChildProcess robot(robotArgs(dir, "udp://127.0.0.1:" + field(first_links[0], "port"), true),
                     dir + "/fw.err");

  bool paused = false;
  Reader r2{&second,
            [&](int statuses) {
              if (!paused && statuses == 6) paused = second.writeLine("7 pause");
            },
            {}};
  Reader r1{&first, {}, {}};
  readToEnd({&r1, &r2});
  const Seen& one = r1.seen;
  const Seen& two = r2.seen;
  EXPECT_EQ(robot.wait(60), std::optional<int>(0)) << readFile(dir + "/fw.err");
  EXPECT_EQ(second.wait(30), std::optional<int>(0)) << readFile(dir + "/second.err");
  EXPECT_EQ(first.wait(30), std::optional<int>(0)) << readFile(dir + "/first.err");

  ASSERT_TRUE(paused);
  ASSERT_FALSE(two.acks.empty()) << "no ACK came back through the first ground station";
  EXPECT_TRUE(has(two.acks[0], "\"result_name\":\"ACCEPTED\"")) << two.acks[0];
  EXPECT_TRUE(one.acks.empty() || has(one.acks[0], "\"sysid\":7"));
  std::string fw_out;
  for (const std::string& l : robot.readAll(10))
    fw_out += l + "\n";
  EXPECT_TRUE(has(fw_out, "Paused")) << fw_out;

  ASSERT_FALSE(one.final_state.empty());
  ASSERT_FALSE(two.final_state.empty());
  const auto report = colorsIn(readFile(dir + "/out/report.json"));
  ASSERT_EQ(report.size(), 3u);
  const auto seen_one = colorsIn(one.final_state);
  const auto seen_two = colorsIn(two.final_state);
  ASSERT_EQ(seen_two.size(), report.size()) << two.final_state;
  for (const auto& [name, want] : report) {
    EXPECT_EQ(seen_two.at(name).samples, want.samples) << name;
    EXPECT_EQ(seen_two.at(name).valid, want.valid) << name;
    EXPECT_EQ(seen_one.at(name).samples, want.samples) << name;
  }
  // The same vehicle state on both: what the second hears is what the first did.
  EXPECT_EQ(field(one.final_state, "state_path"), field(two.final_state, "state_path"));
  EXPECT_EQ(field(one.final_state, "envelopes"), field(two.final_state, "envelopes"));
  EXPECT_EQ(field(one.final_state, "heartbeats"), field(two.final_state, "heartbeats"));
  std::filesystem::remove_all(dir);
}

TEST(Forward, TwoGroundStationsForwardingToEachOtherDoNotLoop) {
  const std::string dir = tempDir("forward_cycle");
  // B: a robot-side port and a forward port, both listening; A forwards to
  // both, so A -> B -> A is a cycle over two links.
  ChildProcess b(
      {AUTOCHROMA_GS_BINARY, "udp-listen://127.0.0.1:0", "--forward", "udp-listen://127.0.0.1:0",
       "--sysid", "250", "--headless", "--exit-idle", "3", "--exit-after", "90"},
      dir + "/b.err");
  const auto b_links = linkLines(b, 2);
  ASSERT_EQ(b_links.size(), 2u) << readFile(dir + "/b.err");
  ChildProcess a({AUTOCHROMA_GS_BINARY, "udp-listen://127.0.0.1:0", "--forward",
                  "udp://127.0.0.1:" + field(b_links[0], "port"), "--forward",
                  "udp://127.0.0.1:" + field(b_links[1], "port"), "--headless", "--exit-idle", "3",
                  "--exit-after", "90"},
                 dir + "/a.err");
  const auto a_links = linkLines(a, 3);
  ASSERT_EQ(a_links.size(), 3u) << readFile(dir + "/a.err");
  ChildProcess robot(robotArgs(dir, "udp://127.0.0.1:" + field(a_links[0], "port"), false),
                     dir + "/fw.err");
  Reader ra{&a, {}, {}}, rb{&b, {}, {}};
  readToEnd({&ra, &rb});
  const Seen& at_a = ra.seen;
  const Seen& at_b = rb.seen;
  EXPECT_EQ(robot.wait(60), std::optional<int>(0)) << readFile(dir + "/fw.err");
  EXPECT_EQ(a.wait(30), std::optional<int>(0));
  EXPECT_EQ(b.wait(30), std::optional<int>(0));
  ASSERT_FALSE(at_a.router.empty());
  ASSERT_FALSE(at_b.router.empty());
  const double robot_frames = std::stod(field(at_a.final_state, "frames"));
  ASSERT_GT(robot_frames, 100);
  const double a_routed = std::stod(field(at_a.router, "routed"));
  const double a_forwarded = std::stod(field(at_a.router, "forwarded"));
  const double b_routed = std::stod(field(at_b.router, "routed"));
  // Each robot frame: to A once, out to B twice; back from B at most once
  // (dropped there as a duplicate). A loop would grow without bound.
  EXPECT_LE(a_routed, 2.1 * robot_frames) << at_a.router;
  EXPECT_LE(a_forwarded, 2.1 * robot_frames) << at_a.router;
  EXPECT_LE(b_routed, 2.1 * robot_frames) << at_b.router;
  EXPECT_GT(std::stod(field(at_b.router, "duplicates")), 0.5 * robot_frames) << at_b.router;
  std::printf("cycle: robot frames %.0f; A routed %.0f forwarded %.0f; B routed %.0f\n",
              robot_frames, a_routed, a_forwarded, b_routed);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing
