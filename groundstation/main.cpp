// autochroma-gs: the ground-station console (docs/groundstation.md).
#include <poll.h>

#include <csignal>
#include <cstdio>
#include <exception>

#include "groundstation/dashboard.hpp"
#include "groundstation/json_output.hpp"
#include "groundstation/options.hpp"
#include "groundstation/pictures.hpp"
#include "groundstation/session.hpp"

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

// One JSON object per decoded message until a stop condition; then the final state.
int runHeadless(gs::Session& session, const gs::Options& options,
                const autochroma::hal::Clock& wall) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  gs::JsonLinesWriter writer(stdout);
  std::string link = "{\"msg\":\"LINK\",\"source\":" + gs::jsonString(session.source().describe());
  if (gs::LiveSource* live = session.live()) {
    if (const auto port = live->udpPort()) link += ",\"port\":" + std::to_string(*port);
    if (const auto pty = live->ptyPath()) link += ",\"pty\":" + gs::jsonString(*pty);
  }
  writer.writeLine(link + "}");
  session.addListener(&writer);
  const int64_t started = wall.nowUs();
  while (g_stop == 0) {
    pollfd fd{session.source().pollFd(), POLLIN, 0};
    if (fd.fd >= 0) {
      ::poll(&fd, 1, 20);
    } else if (session.replay() == nullptr) {
      ::poll(nullptr, 0, 20);
    } else {
      ::poll(nullptr, 0, 1);  // a replay paces itself on its clock
    }
    session.pump();
    const int64_t now = wall.nowUs();
    if (options.exit_after_s && now - started >= static_cast<int64_t>(*options.exit_after_s * 1e6))
      break;
    if (session.source().finished()) break;
    const auto& heard = session.state().link.last_heard_us;
    if (options.exit_idle_s && heard &&
        session.nowUs() - *heard >= static_cast<int64_t>(*options.exit_idle_s * 1e6))
      break;
  }
  writer.writeLine(gs::finalStateJson(session.state()));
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
    auto written = gs::exportPictures(session.state(), options.export_dir);
    if (!written)
      code = fail(written.error(), 1);
    else if (!options.headless)
      for (const std::string& path : written.value())
        std::printf("wrote %s\n", path.c_str());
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
