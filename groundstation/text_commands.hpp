// Operator commands as text, for `autochroma-gs --headless --stdin` (scripts
// and tests command a vehicle of the fleet without a terminal):
//   SYSID start|pause|resume|abort|save|relearn N|relearn-changed
//   SYSID param NAME VALUE
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "base/expected.hpp"
#include "groundstation/command_sender.hpp"

namespace autochroma::groundstation {

struct TextCommand {
  uint8_t sysid = 0;
  Command command = Command::kStart;
  int color = 0;  // kRelearnColor
};
struct TextParamSet {
  uint8_t sysid = 0;
  std::string name;
  double value = 0.0;
};
using TextOrder = std::variant<TextCommand, TextParamSet>;

// The error quotes the line and names the part that is wrong.
base::Expected<TextOrder> parseTextOrder(const std::string& line);

}  // namespace autochroma::groundstation
