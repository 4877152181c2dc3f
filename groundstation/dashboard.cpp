#define NCURSES_NOMACROS 1
#include "groundstation/dashboard.hpp"

#include <curses.h>
#include <poll.h>
#include <unistd.h>

#include <csignal>
#include <vector>

#include "groundstation/canvas.hpp"
#include "groundstation/dashboard_panes.hpp"
#include "groundstation/map_health_view.hpp"
#include "groundstation/param_screen.hpp"
#include "groundstation/pictures.hpp"
#include "groundstation/text_layout.hpp"

namespace autochroma::groundstation {
namespace {

constexpr int kMinWidth = 80;
constexpr int kMinHeight = 24;
constexpr int64_t kFrameUs = 100'000;  // 10 redraws a second

volatile std::sig_atomic_t g_stop = 0;
void onSignal(int) {
  g_stop = 1;
}

enum class Mode { kMain, kParams, kHelp };

const char* const kHelpLines[] = {
    "Keys",
    "  Tab  next vehicle   1..9  vehicle by its place in the list: the rest address it",
    "  s  start a run (only in Idle)      p  pause          r  resume",
    "  a  abort                           l  relearn the selected colour (up/down select)",
    "  L  relearn what the light broke: the colours map health finds failed, or all",
    "  w  save the colour map on the robot (and --export pictures here)",
    "  P  parameter screen: list, edit with range check, the vehicle's answer",
    "  h or ?  this help                  q  quit",
    "Replay (replay:FILE.tlog)",
    "  space  pause/continue   + / -  speed x0.5..x10   left / right  seek 10 s",
    "",
    "Commands are COMMAND_LONG (MAV_CMD_USER_1..5), retried until COMMAND_ACK;",
    "the ACK shows on the bottom line. A silent link shows LINK LOST in red.",
    "",
    "Any key returns.",
};

void drawMain(Canvas& c, Session& s, int selected, const std::string& notice) {
  const VehicleState& v = s.state();
  const int64_t now = s.nowUs();
  const int w = c.width(), h = c.height();
  drawHeader(c, s, {0, 0, 1, w});
  drawStateLine(c, v, now, {1, 0, 1, w});
  const int log_h = std::max(4, (h - 2) / 4);
  const int log_y = h - 1 - log_h;
  const int pose_y = log_y - 1;  // the last row above the log
  const int left_w = w >= 120 ? 78 : w * 62 / 100;
  const int right_x = left_w + 1;
  const int right_w = w - right_x;
  const int colors_h = std::min((pose_y - 3) / 2, static_cast<int>(v.colors.size()) + 2);
  drawColors(c, v, selected, {3, 0, colors_h, left_w});
  int trans_y = 3 + colors_h;
  if (v.map_health) {
    // Before the transitions, which give way: the alarm must be seen.
    const int health_h = std::min(mapHealthLines(*v.map_health), std::max(2, pose_y - trans_y - 1));
    drawMapHealth(c, v, {trans_y, 0, health_h, left_w});
    trans_y += health_h;
  }
  drawTransitions(c, v, {trans_y, 0, std::max(1, pose_y - trans_y), left_w});
  drawPose(c, v, {pose_y, 0, 1, left_w});
  // The fleet's list first; it gives way to the pictures past a few vehicles.
  const int list_h = std::min(vehicleListLines(s), std::max(2, (pose_y - 8) / 2));
  drawVehicles(c, s, {3, right_x, list_h, right_w});
  const int link_y = 3 + list_h;
  drawLinkHealth(c, v, now, {link_y, right_x, 4, right_w});
  drawPictures(c, v, {link_y + 5, right_x, pose_y - link_y - 4, right_w});
  drawLog(c, v, {log_y, 0, log_h, w});
  drawCommandLine(c, s, notice, {h - 1, 0, 1, w});
}

}  // namespace

int runDashboard(Session& session, const Options& options, const hal::Clock& wall) {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  Canvas canvas;
  ParamScreen params;
  Mode mode = Mode::kMain;
  int selected = 0;
  std::string notice;
  int64_t notice_until = 0;
  const int64_t started = wall.nowUs();
  int64_t next_frame = 0;
  bool quit = false;
  while (!quit && g_stop == 0) {
    std::vector<pollfd> fds{{STDIN_FILENO, POLLIN, 0}};
    for (const int fd : session.pollFds())
      fds.push_back({fd, POLLIN, 0});
    const int64_t wait_us = std::max<int64_t>(0, next_frame - wall.nowUs());
    ::poll(fds.data(), fds.size(), static_cast<int>(std::min<int64_t>(wait_us / 1000, 20)));
    session.pump();
    const int64_t now = wall.nowUs();
    if (options.exit_after_s && now - started >= static_cast<int64_t>(*options.exit_after_s * 1e6))
      break;
    auto say = [&](std::string text) {
      notice = std::move(text);
      notice_until = now + 3'000'000;
    };
    for (int k = canvas.key(); k >= 0; k = canvas.key()) {
      if (mode == Mode::kHelp) {
        mode = Mode::kMain;
        canvas.invalidate();
        continue;
      }
      if (mode == Mode::kParams) {
        if (!params.key(k, session)) {
          mode = Mode::kMain;
          canvas.invalidate();
        }
        continue;
      }
      const int ncolors = static_cast<int>(session.state().colors.size());
      ReplaySource* replay = session.replay();
      const bool live = replay == nullptr;
      switch (k) {
        case 'q':
          quit = true;
          break;
        case 'h':
        case '?':
          mode = Mode::kHelp;
          canvas.invalidate();
          break;
        case 'P':
          mode = Mode::kParams;
          params.open(session);
          canvas.invalidate();
          break;
        case '\t':
          session.selectNext();
          selected = 0;
          break;
        case '1':
        case '2':
        case '3':
        case '4':
        case '5':
        case '6':
        case '7':
        case '8':
        case '9':
          if (session.selectIndex(static_cast<size_t>(k - '1'))) {
            selected = 0;
          } else {
            say(format("no vehicle %c in the list", k));
          }
          break;
        case KEY_UP:
          if (ncolors > 0) selected = (selected + ncolors - 1) % ncolors;
          break;
        case KEY_DOWN:
          if (ncolors > 0) selected = (selected + 1) % ncolors;
          break;
        case 's':
        case 'p':
        case 'r':
        case 'a':
        case 'l':
        case 'L':
        case 'w': {
          if (!live) {
            say("replay: commands go nowhere");
            break;
          }
          if (k == 'l' && ncolors == 0) {
            say("no colour to relearn yet");
            break;
          }
          const Command cmd = k == 's'   ? Command::kStart
                              : k == 'p' ? Command::kPause
                              : k == 'r' ? Command::kResume
                              : k == 'a' ? Command::kAbort
                              : k == 'l' ? Command::kRelearnColor
                              : k == 'L' ? Command::kRelearnChanged
                                         : Command::kSaveMap;
          const int color =
              ncolors > 0 ? session.state().colors[static_cast<size_t>(selected % ncolors)].index
                          : 0;
          if (!session.send(cmd, color)) {
            say("no vehicle to command yet");
            break;
          }
          if (k == 'w' && !options.export_dir.empty()) {
            auto written = exportPictures(session.state(), options.export_dir);
            say(written ? format("exported %zu pictures to %s", written.value().size(),
                                 options.export_dir.c_str())
                        : written.error());
          }
          break;
        }
        case ' ':
          if (replay) replay->setPaused(!replay->paused());
          break;
        case '+':
          if (replay) replay->faster();
          break;
        case '-':
          if (replay) replay->slower();
          break;
        case KEY_LEFT:
          if (replay) replay->seek(-10'000'000);
          break;
        case KEY_RIGHT:
          if (replay) replay->seek(10'000'000);
          break;
        default:
          break;
      }
    }
    if (now < next_frame) continue;
    next_frame = now + kFrameUs;
    if (now > notice_until) notice.clear();
    canvas.beginFrame();
    if (canvas.width() < kMinWidth || canvas.height() < kMinHeight) {
      canvas.text(0, 0,
                  format("autochroma-gs needs at least %dx%d; this terminal is %dx%d.", kMinWidth,
                         kMinHeight, canvas.width(), canvas.height()),
                  canvas.width(), Tone::kWarn);
      canvas.text(1, 0, "Enlarge it, or press q to quit.", canvas.width());
    } else if (mode == Mode::kHelp) {
      int y = 0;
      for (const char* line : kHelpLines) {
        const bool heading = line[0] != ' ' && line[0] != '\0';
        canvas.text(y++, 0, line, canvas.width(), heading ? Tone::kBold : Tone::kNormal);
      }
    } else if (mode == Mode::kParams) {
      params.draw(canvas, session);
    } else {
      drawMain(canvas, session, selected, notice);
    }
    canvas.present();
  }
  return 0;
}

}  // namespace autochroma::groundstation
