// The command line of autochroma-gs (docs/groundstation.md):
//   autochroma-gs [URL...] [--forward URL]... [--sysid N] [--headless [--stdin]]
//                 [--record FILE.tlog] [--export DIR] [--key-file F]
//                 [--speed X] [--lost-after S] [--exit-after S] [--exit-idle S]
// URL defaults to udp-listen://:14550; replay:FILE.tlog replays a capture.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::groundstation {

struct Options {
  static constexpr const char* kDefaultUrl = "udp-listen://:14550";
  static constexpr uint8_t kDefaultSysid = 255;
  std::vector<std::string> urls{kDefaultUrl};  // the robots' links
  std::vector<std::string> forwards;           // --forward: other tools, relayed both ways
  uint8_t sysid = kDefaultSysid;               // ours on the links
  bool headless = false;
  bool stdin_commands = false;  // headless: operator commands on standard input
  bool help = false;
  std::string record_path;
  std::string export_dir;
  std::string key_file;
  double speed = 1.0;  // replay only
  double lost_after_s = 3.0;
  std::optional<double> exit_after_s;  // wall seconds, then quit (scripts, tests)
  std::optional<double> exit_idle_s;   // quit after this much silence once heard from
  bool replay() const { return urls.size() == 1 && urls[0].rfind("replay:", 0) == 0; }
  std::string replayPath() const { return urls[0].substr(7); }
};

// Errors are one line naming the argument.
base::Expected<Options> parseOptions(int argc, char** argv);
const char* helpText();

}  // namespace autochroma::groundstation
