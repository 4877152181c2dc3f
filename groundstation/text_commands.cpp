#include "groundstation/text_commands.hpp"

#include <cstdlib>
#include <sstream>
#include <vector>

namespace autochroma::groundstation {

base::Expected<TextOrder> parseTextOrder(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;)
    words.push_back(w);
  const auto bad = [&](const std::string& why) -> base::Expected<TextOrder> {
    return base::Error{"'" + line + "': " + why};
  };
  if (words.size() < 2) return bad("want SYSID COMMAND");
  char* end = nullptr;
  const long id = std::strtol(words[0].c_str(), &end, 10);
  if (*end != '\0' || id < 1 || id > 255) return bad("'" + words[0] + "' is not a system id");
  const auto sysid = static_cast<uint8_t>(id);
  const std::string& verb = words[1];
  if (verb == "param") {
    if (words.size() != 4) return bad("want SYSID param NAME VALUE");
    const double value = std::strtod(words[3].c_str(), &end);
    if (*end != '\0') return bad("'" + words[3] + "' is not a number");
    return TextOrder{TextParamSet{sysid, words[2], value}};
  }
  TextCommand c{sysid};
  if (verb == "relearn") {
    if (words.size() != 3) return bad("want SYSID relearn COLOUR_INDEX");
    const long color = std::strtol(words[2].c_str(), &end, 10);
    if (*end != '\0' || color < 0 || color > 255)
      return bad("'" + words[2] + "' is not a colour index");
    c.command = Command::kRelearnColor;
    c.color = static_cast<int>(color);
    return TextOrder{c};
  }
  if (words.size() != 2) return bad("'" + verb + "' takes no argument");
  if (verb == "start") {
    c.command = Command::kStart;
  } else if (verb == "pause") {
    c.command = Command::kPause;
  } else if (verb == "resume") {
    c.command = Command::kResume;
  } else if (verb == "abort") {
    c.command = Command::kAbort;
  } else if (verb == "save") {
    c.command = Command::kSaveMap;
  } else if (verb == "relearn-changed") {
    c.command = Command::kRelearnChanged;
  } else {
    return bad("unknown command '" + verb +
               "' (start, pause, resume, abort, save, relearn N, relearn-changed, param)");
  }
  return TextOrder{c};
}

}  // namespace autochroma::groundstation
