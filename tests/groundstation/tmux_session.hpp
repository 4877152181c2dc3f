// A tmux server of the test's own (its socket named after the process), for
// the tests that run the dashboard in a real terminal: start a session,
// send keys, capture the pane, and wait for text with a deadline. The
// destructor kills the server, so nothing outlives the test.
#pragma once

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <regex>
#include <string>

namespace autochroma::groundstation::testing {

class Tmux {
 public:
  explicit Tmux(const std::string& name = "ui")
      : socket_("autochroma_gs_" + name + "_" + std::to_string(::getpid())) {}
  ~Tmux() { run("kill-server 2>/dev/null"); }
  Tmux(const Tmux&) = delete;
  Tmux& operator=(const Tmux&) = delete;

  static bool available() { return std::system("tmux -V >/dev/null 2>&1") == 0; }

  int run(const std::string& args) {
    return std::system(("tmux -L " + socket_ + " " + args + " >/dev/null").c_str());
  }
  // The screen's text; with `attributes`, its colours and bold as escapes.
  std::string capture(bool attributes = false) {
    std::string out;
    const std::string flags = attributes ? "-e -p" : "-p";
    FILE* p = ::popen(
        ("tmux -L " + socket_ + " capture-pane " + flags + " -t gs 2>/dev/null").c_str(), "r");
    if (p == nullptr) return out;
    char buf[4096];
    while (size_t n = std::fread(buf, 1, sizeof buf, p))
      out.append(buf, n);
    ::pclose(p);
    return out;
  }
  // Polls the screen until `ok` holds or the deadline passes; returns the
  // last screen. `between` runs before each capture (a fake robot's turn).
  std::string waitFor(const std::function<bool(const std::string&)>& ok, double timeout_s,
                      const std::function<void()>& between = {}) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    std::string screen;
    while (std::chrono::steady_clock::now() < deadline) {
      if (between) between();
      screen = capture();
      if (ok(screen)) return screen;
      ::poll(nullptr, 0, 50);  // pacing between captures, not synchronisation
    }
    return screen;
  }
  // After q: true once the session has ended, within the deadline.
  bool waitGone(double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (run("has-session -t gs 2>/dev/null") == 0) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      ::poll(nullptr, 0, 50);
    }
    return true;
  }

 private:
  std::string socket_;
};

inline bool has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

// Starts the ground station `binary` in a 100x30 pane, listening on a free
// loopback UDP port, with `args` after the link. Returns the port it printed,
// or "" when it printed none within 30 s; `screen` is the last screen.
inline std::string startListeningGroundStation(Tmux& tmux, const std::string& binary,
                                               const std::string& args, bool truecolor,
                                               std::string& screen) {
  const std::string command = std::string("env TERM=tmux-256color LANG=C.UTF-8 ") +
                              (truecolor ? "COLORTERM=truecolor " : "") + binary +
                              " udp-listen://127.0.0.1:0 " + args;
  if (tmux.run("new-session -d -s gs -x 100 -y 30 '" + command + "'") != 0) return "";
  screen = tmux.waitFor([](const std::string& s) { return has(s, "udp-listen://127.0.0.1:"); }, 30);
  std::smatch port;
  if (!std::regex_search(screen, port, std::regex("udp-listen://127\\.0\\.0\\.1:(\\d+)")))
    return "";
  return port[1].str();
}

}  // namespace autochroma::groundstation::testing
