#include "groundstation/options.hpp"

#include <cmath>
#include <cstdlib>
#include <string_view>

namespace autochroma::groundstation {
namespace {

base::Expected<double> parseSeconds(std::string_view flag, const std::string& text, double min,
                                    double max) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < min || v > max) {
    return base::Error{std::string(flag) + ": '" + text + "' is not a number in " +
                       std::to_string(min).substr(0, 4) + ".." + std::to_string(max).substr(0, 6)};
  }
  return v;
}

}  // namespace

const char* helpText() {
  return R"(usage: autochroma-gs [URL...] [--forward URL]... [--sysid N]
                     [--headless [--stdin]] [--record FILE.tlog] [--export DIR]
                     [--key-file F] [--speed X] [--lost-after S] [--exit-after S]
                     [--exit-idle S]

The autochroma ground station: a full-screen dashboard of the robots' states,
colour models, pose, link health, segmented thumbnail and free-space map, with
commands and parameter editing (docs/groundstation.md). Every system heard on
any link is a vehicle of its own; one is selected at a time.

URL (default udp-listen://:14550), one or more:
  udp-listen://[HOST]:PORT   listen for robots, each answered at its own
                             address (port 0: any free port)
  udp://HOST:PORT            send to and hear from HOST:PORT
  serial:PATH?baud=N         a serial radio (default 57600 baud)
  pty                        a new pseudo-terminal; its path is shown
  pty:PATH?baud=N            an existing tty or pty
  file:PATH?mode=read        a raw byte capture
  replay:FILE.tlog           a recording, on its own timestamps

  --forward URL   relay frames both ways between the robots' links and URL
                  (QGroundControl, MAVProxy, another autochroma-gs), by MAVLink
                  routing: learnt per system and component, no loops; repeatable
  --sysid N       our system id on the links, 1..255 (default 255); two ground
                  stations sharing robots need two
  --headless      no dashboard: one JSON object per decoded message on stdout,
                  and a FINAL_STATE object per vehicle at exit
  --stdin         headless: read commands on standard input, one a line:
                  SYSID start|pause|resume|abort|save|relearn N|relearn-changed
                  or SYSID param NAME VALUE
  --record F      record every frame received into F (.tlog)
  --export DIR    write DIR/thumbnail.png, colormap-slices.png (rebuilt from
                  the streamed models) and freespace.png at exit and on 'w'
  --key-file F    32-byte MAVLink signing key: commands and PARAM_SET are signed
                  and received signatures checked
  --speed X       replay speed, 0.5 to 10 (default 1)
  --lost-after S  silence before the link counts as lost (default 3)
  --exit-after S  quit after S seconds (scripts and tests)
  --exit-idle S   quit after S seconds of silence once the vehicle was heard,
                  or at the end of a replay
Dashboard keys: Tab or 1..9 select a vehicle; s start, p pause, r resume,
a abort, l relearn the selected colour (up/down select), w save map,
P parameters, h or ? help, q quit;
replay: space pause, +/- speed, left/right seek 10 s.
)";
}

base::Expected<Options> parseOptions(int argc, char** argv) {
  Options o;
  bool have_url = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& out) -> base::Status {
      if (i + 1 >= argc) return base::Error{arg + " needs a value"};
      out = argv[++i];
      return base::Ok{};
    };
    std::string text;
    if (arg == "--help" || arg == "-h") {
      o.help = true;
    } else if (arg == "--headless") {
      o.headless = true;
    } else if (arg == "--stdin") {
      o.stdin_commands = true;
    } else if (arg == "--forward") {
      if (auto ok = value(text); !ok) return base::Error{ok.error()};
      o.forwards.push_back(text);
    } else if (arg == "--sysid") {
      if (auto ok = value(text); !ok) return base::Error{ok.error()};
      char* end = nullptr;
      const long id = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || id < 1 || id > 255)
        return base::Error{"--sysid: '" + text + "' is not a system id in 1..255"};
      o.sysid = static_cast<uint8_t>(id);
    } else if (arg == "--record") {
      if (auto ok = value(o.record_path); !ok) return base::Error{ok.error()};
    } else if (arg == "--export") {
      if (auto ok = value(o.export_dir); !ok) return base::Error{ok.error()};
    } else if (arg == "--key-file") {
      if (auto ok = value(o.key_file); !ok) return base::Error{ok.error()};
    } else if (arg == "--speed" || arg == "--lost-after" || arg == "--exit-after" ||
               arg == "--exit-idle") {
      if (auto ok = value(text); !ok) return base::Error{ok.error()};
      const bool speed = arg == "--speed";
      auto v = parseSeconds(arg, text, speed ? 0.5 : 0.1, speed ? 10.0 : 86400.0);
      if (!v) return base::Error{v.error()};
      if (speed) o.speed = v.value();
      if (arg == "--lost-after") o.lost_after_s = v.value();
      if (arg == "--exit-after") o.exit_after_s = v.value();
      if (arg == "--exit-idle") o.exit_idle_s = v.value();
    } else if (arg.rfind("--", 0) == 0) {
      return base::Error{"unknown option '" + arg + "' (see --help)"};
    } else {
      if (!have_url) o.urls.clear();
      o.urls.push_back(arg);
      have_url = true;
    }
  }
  for (const std::string& url : o.urls) {
    if (url.rfind("replay:", 0) == 0 && o.urls.size() > 1)
      return base::Error{"'" + url + "': a replay is the only source, not one of several"};
  }
  for (const std::string& url : o.forwards) {
    if (url.rfind("replay:", 0) == 0) return base::Error{"--forward '" + url + "': not a link"};
  }
  if (o.replay() && !o.forwards.empty())
    return base::Error{"--forward: a replay has no robots to relay"};
  if (o.stdin_commands && !o.headless) return base::Error{"--stdin is for --headless"};
  if (o.replay() && o.replayPath().empty()) return base::Error{"replay: needs a FILE.tlog"};
  if (!o.replay() && o.speed != 1.0) return base::Error{"--speed is for replay:FILE.tlog only"};
  return o;
}

}  // namespace autochroma::groundstation
