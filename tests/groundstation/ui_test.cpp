// The dashboard in a real terminal: tmux runs autochroma-gs at 100x30, the
// firmware streams a run to it over UDP on 127.0.0.1, and capture-pane must
// show the state and the colours; the 'p' key must send a pause that the
// firmware acknowledges (ACCEPTED on the bottom line, Paused in its output).
// Every wait is a wait-for-text loop with a deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <regex>

#include "child_process.hpp"
#include "process_test_support.hpp"

namespace autochroma::groundstation::testing {
namespace {

class Tmux {
 public:
  Tmux() : socket_("autochroma_gs_ui_" + std::to_string(::getpid())) {}
  ~Tmux() { run("kill-server 2>/dev/null"); }
  int run(const std::string& args) {
    return std::system(("tmux -L " + socket_ + " " + args + " >/dev/null").c_str());
  }
  std::string capture() {
    std::string out;
    FILE* p = ::popen(("tmux -L " + socket_ + " capture-pane -p -t gs 2>/dev/null").c_str(), "r");
    if (p == nullptr) return out;
    char buf[4096];
    while (size_t n = std::fread(buf, 1, sizeof buf, p))
      out.append(buf, n);
    ::pclose(p);
    return out;
  }
  // Polls the screen until `ok` holds or the deadline passes; returns the last screen.
  std::string waitFor(const std::function<bool(const std::string&)>& ok, double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    std::string screen;
    while (std::chrono::steady_clock::now() < deadline) {
      screen = capture();
      if (ok(screen)) return screen;
      ::poll(nullptr, 0, 50);  // pacing between captures, not synchronisation
    }
    return screen;
  }

 private:
  std::string socket_;
};

bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

TEST(Dashboard, ShowsStateAndColoursAndAPauseKeyIsAcknowledged) {
  if (std::system("tmux -V >/dev/null 2>&1") != 0) GTEST_SKIP() << "tmux is not installed";
  const std::string dir = tempDir("ui");
  Tmux tmux;
  const std::string command = "env TERM=tmux-256color LANG=C.UTF-8 COLORTERM=truecolor " +
                              std::string(AUTOCHROMA_GS_BINARY) +
                              " udp-listen://127.0.0.1:0 --exit-after 180";
  ASSERT_EQ(tmux.run("new-session -d -s gs -x 100 -y 30 '" + command + "'"), 0);
  std::string screen =
      tmux.waitFor([](const std::string& s) { return has(s, "udp-listen://127.0.0.1:"); }, 30);
  std::smatch port;
  ASSERT_TRUE(std::regex_search(screen, port, std::regex("udp-listen://127\\.0\\.0\\.1:(\\d+)")))
      << screen;
  EXPECT_TRUE(has(screen, "waiting for a vehicle")) << screen;

  // The lab world: long enough a run that it is still learning when the key comes.
  ChildProcess fw({AUTOCHROMA_BINARY, "run", "--world", AUTOCHROMA_WORLDS_DIR "/lab.textproto",
                   "--max-time", "60", "--skip-localization", "--out", dir + "/out", "--telemetry",
                   "udp://127.0.0.1:" + port[1].str()},
                  dir + "/fw.err");
  screen = tmux.waitFor(
      [](const std::string& s) {
        return has(s, "vehicle 1") && has(s, "State: Learning") && has(s, "pink") &&
               has(s, "yellow");
      },
      60);
  ASSERT_TRUE(has(screen, "State: Learning")) << screen;
  EXPECT_TRUE(has(screen, "colour")) << screen;
  EXPECT_TRUE(has(screen, "Link ok")) << screen;

  ASSERT_EQ(tmux.run("send-keys -t gs p"), 0);
  screen = tmux.waitFor([](const std::string& s) { return has(s, "pause: ACK"); }, 30);
  EXPECT_TRUE(has(screen, "pause: ACK ACCEPTED")) << screen;
  screen = tmux.waitFor([](const std::string& s) { return has(s, "State: Paused"); }, 30);
  EXPECT_TRUE(has(screen, "State: Paused")) << screen;
  std::ofstream(dir + "/../autochroma_gs_ui_capture.txt") << screen;

  // The firmware saw the pause: its own log names the Paused state.
  std::string fw_out;
  for (const std::string& line : fw.readAll(120))
    fw_out += line + "\n";
  EXPECT_TRUE(has(fw_out, "Paused")) << fw_out;

  ASSERT_EQ(tmux.run("send-keys -t gs q"), 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (tmux.run("has-session -t gs 2>/dev/null") == 0 &&
         std::chrono::steady_clock::now() < deadline)
    ::poll(nullptr, 0, 50);
  EXPECT_NE(tmux.run("has-session -t gs 2>/dev/null"), 0) << "q did not quit";
  std::filesystem::remove_all(dir);
}

TEST(Dashboard, SaysSoBelow80x24) {
  if (std::system("tmux -V >/dev/null 2>&1") != 0) GTEST_SKIP() << "tmux is not installed";
  Tmux tmux;
  const std::string command = "env TERM=tmux-256color LANG=C.UTF-8 " +
                              std::string(AUTOCHROMA_GS_BINARY) +
                              " udp-listen://127.0.0.1:0 --exit-after 60";
  ASSERT_EQ(tmux.run("new-session -d -s gs -x 70 -y 20 '" + command + "'"), 0);
  const std::string screen =
      tmux.waitFor([](const std::string& s) { return has(s, "needs at least 80x24"); }, 30);
  EXPECT_TRUE(has(screen, "needs at least 80x24")) << screen;
}

}  // namespace
}  // namespace autochroma::groundstation::testing
