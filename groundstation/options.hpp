// The command line of autochroma-gs (docs/architecture.md):
//   autochroma-gs [URL] [--headless] [--record FILE.tlog] [--export DIR] [--key-file F]
//                 [--speed X] [--lost-after S] [--exit-after S] [--exit-idle S]
// URL defaults to udp-listen://:14550; replay:FILE.tlog replays a capture.
#pragma once

#include <optional>
#include <string>

#include "base/expected.hpp"

namespace autochroma::groundstation {

struct Options {
  static constexpr const char* kDefaultUrl = "udp-listen://:14550";
  std::string url = kDefaultUrl;
  bool headless = false;
  bool help = false;
  std::string record_path;
  std::string export_dir;
  std::string key_file;
  double speed = 1.0;  // replay only
  double lost_after_s = 3.0;
  std::optional<double> exit_after_s;  // wall seconds, then quit (scripts, tests)
  std::optional<double> exit_idle_s;   // quit after this much silence once heard from
  bool replay() const { return url.rfind("replay:", 0) == 0; }
  std::string replayPath() const { return url.substr(7); }
};

// Errors are one line naming the argument.
base::Expected<Options> parseOptions(int argc, char** argv);
const char* helpText();

}  // namespace autochroma::groundstation
