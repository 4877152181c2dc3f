// autochroma-gs: the ground-station console (docs/groundstation.md).
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "groundstation/dashboard.hpp"
#include "groundstation/json_output.hpp"
#include "groundstation/options.hpp"
#include "groundstation/pictures.hpp"
#include "groundstation/session.hpp"
#include "groundstation/text_commands.hpp"

namespace gs = autochroma::groundstation;

namespace {

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
  g_stop = 1;
}

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "autochroma-gs: %s\n", message.c_str());
  return code;
}

// Reads what is waiting on stdin (non-blocking) and acts on each whole line.
class StdinOrders {
 public:
  explicit StdinOrders(gs::JsonLinesWriter& writer) : writer_(writer) {
    ::fcntl(STDIN_FILENO, F_SETFL, ::fcntl(STDIN_FILENO, F_GETFL) | O_NONBLOCK);
  }
  // False at end of input.
  bool poll(gs::Session& session) {
    char chunk[4096];
    for (;;) {
      const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
      if (n == 0) return false;
      if (n < 0) break;
      pending_.append(chunk, static_cast<size_t>(n));
    }
    for (size_t nl = pending_.find('\n'); nl != std::string::npos; nl = pending_.find('\n')) {
      const std::string line = pending_.substr(0, nl);
      pending_.erase(0, nl + 1);
      if (line.find_first_not_of(" \t\r") != std::string::npos) act(session, line);
    }
    return true;
  }

 private:
  void act(gs::Session& session, const std::string& line) {
    auto order = gs::parseTextOrder(line);
    if (!order) return say("ORDER_ERROR", 0, order.error());
    const uint8_t sysid = std::visit([](const auto& o) { return o.sysid; }, order.value());
    gs::Vehicle* v = session.fleet().find(sysid);
    if (v == nullptr) return say("ORDER_ERROR", sysid, "no vehicle " + std::to_string(sysid));
    if (const auto* c = std::get_if<gs::TextCommand>(&order.value())) {
      v->commands().send(c->command, session.nowUs(), c->color);
      return say("ORDER_SENT", sysid, gs::commandName(c->command));
    }
    const auto& p = std::get<gs::TextParamSet>(order.value());
    if (auto ok = v->params().set(p.name, p.value, session.nowUs()); !ok)
      return say("ORDER_ERROR", sysid, ok.error());
    say("ORDER_SENT", sysid, "param " + p.name);
  }
  void say(const char* msg, uint8_t sysid, const std::string& text) {
    writer_.writeLine(std::string("{\"msg\":\"") + msg + "\",\"sysid\":" + std::to_string(sysid) +
                      ",\"text\":" + gs::jsonString(text) + "}");
  }

  gs::JsonLinesWriter& writer_;
  std::string pending_;
};

void pollInputs(const std::vector<int>& fds, int timeout_ms) {
  std::vector<pollfd> p;
  for (const int fd : fds)
    p.push_back({fd, POLLIN, 0});
  ::poll(p.data(), p.size(), timeout_ms);
}

// One JSON object per decoded message until a stop condition; then the final
// state of each vehicle.
int runHeadless(gs::Session& session, const gs::Options& options,
                const autochroma::hal::Clock& wall) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  gs::JsonLinesWriter writer(stdout);
  if (gs::LinkSet* links = session.links()) {
    // One line per link, in command-line order: what each peer needs to find us.
    for (const gs::OpenedLink& l : links->opened()) {
      std::string line = "{\"msg\":\"LINK\",\"source\":" + gs::jsonString(l.description);
      if (l.udp_port) line += ",\"port\":" + std::to_string(*l.udp_port);
      if (l.pty) line += ",\"pty\":" + gs::jsonString(*l.pty);
      if (l.forward) line += ",\"forward\":true";
      writer.writeLine(line + "}");
    }
  } else {
    writer.writeLine("{\"msg\":\"LINK\",\"source\":" + gs::jsonString(session.describe()) + "}");
  }
  session.addListener(&writer);
  std::optional<StdinOrders> orders;
  if (options.stdin_commands) orders.emplace(writer);
  const int64_t started = wall.nowUs();
  while (g_stop == 0) {
    std::vector<int> fds = session.pollFds();
    if (orders) fds.push_back(STDIN_FILENO);
    if (!fds.empty()) {
      pollInputs(fds, 20);
    } else {
      ::poll(nullptr, 0, session.replay() == nullptr ? 20 : 1);  // a replay paces itself
    }
    session.pump();
    if (orders && !orders->poll(session)) orders.reset();
    const int64_t now = wall.nowUs();
    if (options.exit_after_s && now - started >= static_cast<int64_t>(*options.exit_after_s * 1e6))
      break;
    if (session.finished()) break;
    const auto heard = session.fleet().lastHeardUs();
    if (options.exit_idle_s && heard &&
        session.nowUs() - *heard >= static_cast<int64_t>(*options.exit_idle_s * 1e6))
      break;
  }
  if (gs::LinkSet* links = session.links())
    writer.writeLine(gs::routerJson(session.router().counters(), links->endpoints()));
  if (session.fleet().vehicles().empty()) writer.writeLine(gs::finalStateJson(session.state()));
  for (const auto& v : session.fleet().vehicles())
    writer.writeLine(gs::finalStateJson(v->state()));
  return 0;
}

}  // namespace

namespace {

int runGroundStation(int argc, char** argv) {
  auto parsed = gs::parseOptions(argc, argv);
  if (!parsed) return fail(parsed.error(), 2);
  const gs::Options& options = parsed.value();
  if (options.help) {
    std::fputs(gs::helpText(), stdout);
    return 0;
  }
  gs::SteadyClock wall;
  auto opened = gs::Session::open(options, wall);
  if (!opened) return fail(opened.error(), 1);
  gs::Session& session = *opened.value();
  const int status = options.headless ? runHeadless(session, options, wall)
                                      : gs::runDashboard(session, options, wall);
  int code = status;
  if (!options.export_dir.empty()) {
    // One vehicle's pictures in DIR; several vehicles' in DIR/sysid-N.
    const auto& vehicles = session.fleet().vehicles();
    for (const auto& v : vehicles) {
      const std::string dir = vehicles.size() == 1
                                  ? options.export_dir
                                  : options.export_dir + "/sysid-" + std::to_string(v->sysid());
      auto written = gs::exportPictures(v->state(), dir);
      if (!written)
        code = fail(written.error(), 1);
      else if (!options.headless)
        for (const std::string& path : written.value())
          std::printf("wrote %s\n", path.c_str());
    }
  }
  if (auto closed = session.finish(); !closed) code = fail(closed.error(), 1);
  if (session.recorder() && !session.recorder()->error().empty())
    code = fail(session.recorder()->error(), 1);
  return code;
}

}  // namespace

// What still throws (a library's bad_alloc, a logic error) ends the console
// with one line and exit code 1, never a core dump.
int main(int argc, char** argv) {
  try {
    return runGroundStation(argc, argv);
  } catch (const std::exception& e) {
    return fail(std::string("internal error: ") + e.what(), 1);
  } catch (...) {
    return fail("internal error (unknown exception)", 1);
  }
}
