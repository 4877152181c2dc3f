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
  return R"(usage: autochroma-gs [URL] [--headless] [--record FILE.tlog] [--export DIR]
                     [--key-file F] [--speed X] [--lost-after S] [--exit-after S]
                     [--exit-idle S]

The autochroma ground station: a full-screen dashboard of the robot's state,
colour models, pose, link health, segmented thumbnail and free-space map, with
commands and parameter editing (docs/groundstation.md).

URL (default udp-listen://:14550):
  udp-listen://[HOST]:PORT   listen for the robot (port 0: any free port)
  udp://HOST:PORT            send to and hear from HOST:PORT
  serial:PATH?baud=N         a serial radio (default 57600 baud)
  pty                        a new pseudo-terminal; its path is shown
  pty:PATH?baud=N            an existing tty or pty
  file:PATH?mode=read        a raw byte capture
  replay:FILE.tlog           a recording, on its own timestamps

  --headless      no dashboard: one JSON object per decoded message on stdout,
                  and a FINAL_STATE object at exit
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
Dashboard keys: s start, p pause, r resume, a abort, l relearn the selected
colour (up/down select), w save map, P parameters, h or ? help, q quit;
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
    } else if (have_url) {
      return base::Error{"one URL only, got '" + o.url + "' and '" + arg + "'"};
    } else {
      o.url = arg;
      have_url = true;
    }
  }
  if (o.replay() && o.replayPath().empty()) return base::Error{"replay: needs a FILE.tlog"};
  if (!o.replay() && o.speed != 1.0) return base::Error{"--speed is for replay:FILE.tlog only"};
  return o;
}

}  // namespace autochroma::groundstation
