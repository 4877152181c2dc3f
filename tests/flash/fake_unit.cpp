#include "fake_unit.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

namespace autochroma::flash_test {
namespace fs = std::filesystem;

std::string mapIntoRoot(const fs::path& root, const std::string& word) {
  if (!word.empty() && word[0] == '/') return root.string() + word;
  if (const auto eq = word.find("=/"); eq != std::string::npos && word.rfind("-", 0) == 0) {
    return word.substr(0, eq + 1) + root.string() + word.substr(eq + 1);
  }
  return word;
}

std::vector<std::string> splitUnitWords(const std::string& value) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < value.size(); ++i) {
    const char c = value[i];
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else if (c == '\\' && i + 1 < value.size()) {
        word += value[++i];
      } else {
        word += c;
      }
    } else if (c == '"' || c == '\'') {
      quote = c;
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else if (c == '\\' && i + 1 < value.size()) {
      word += value[++i];
      in_word = true;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return words;
}

std::optional<double> parseTimeSpan(const std::string& value) {
  if (value == "infinity") return 0.0;
  std::istringstream in(value);
  double total = 0;
  bool any = false;
  while (in >> std::ws && !in.eof()) {
    double n = 0;
    if (!(in >> n)) return std::nullopt;
    std::string unit;
    while (std::isalpha(in.peek()) != 0)
      unit += static_cast<char>(in.get());
    if (unit.empty() || unit == "s" || unit == "sec") {
      total += n;
    } else if (unit == "ms" || unit == "msec") {
      total += n / 1000;
    } else if (unit == "min" || unit == "m") {
      total += n * 60;
    } else if (unit == "h" || unit == "hr") {
      total += n * 3600;
    } else {
      return std::nullopt;
    }
    any = true;
  }
  if (!any) return std::nullopt;
  return total;
}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// systemd's specifiers that name directories or the unit, as on a system
// manager; the rest are rare in a service's own file.
std::string expandSpecifiers(const std::string& value, const std::string& name) {
  std::string out;
  for (size_t i = 0; i < value.size(); ++i) {
    if (value[i] != '%' || i + 1 == value.size()) {
      out += value[i];
      continue;
    }
    switch (value[++i]) {
      case '%':
        out += '%';
        break;
      case 'n':
        out += name + ".service";
        break;
      case 'N':
      case 'p':
        out += name;
        break;
      case 'S':
        out += "/var/lib";
        break;
      case 'C':
        out += "/var/cache";
        break;
      case 'L':
        out += "/var/log";
        break;
      case 't':
        out += "/run";
        break;
      case 'E':
        out += "/etc";
        break;
      default:
        out += '%';
        out += value[i];
    }
  }
  return out;
}

}  // namespace

UnitOrError loadServiceUnit(const fs::path& root, const std::string& given) {
  std::string name = given;
  if (name.ends_with(".service")) name.resize(name.size() - 8);
  fs::path file;
  for (const char* dir : {"etc/systemd/system", "lib/systemd/system", "usr/lib/systemd/system"}) {
    if (fs::exists(root / dir / (name + ".service"))) {
      file = root / dir / (name + ".service");
      break;
    }
  }
  if (file.empty()) return {std::nullopt, "Unit " + name + ".service not found."};
  std::ifstream in(file);
  ServiceUnit unit;
  unit.name = name;
  unit.file = file;
  std::string section, line, exec_start;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    // A backslash at the end joins the next line, as systemd reads it.
    while (!line.empty() && line.back() == '\\') {
      std::string next;
      if (!std::getline(in, next)) break;
      ++line_no;
      line.back() = ' ';
      line += next;
    }
    line = trim(line);
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      section = line;
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      return {std::nullopt, file.string() + ":" + std::to_string(line_no) + ": not KEY=VALUE"};
    }
    if (section != "[Service]") continue;
    const std::string key = trim(line.substr(0, eq));
    const std::string value = expandSpecifiers(trim(line.substr(eq + 1)), name);
    const auto where = file.string() + ":" + std::to_string(line_no) + ": " + key + ": ";
    if (key == "ExecStart") {
      exec_start = value;
    } else if (key == "Type") {
      unit.type = value;
    } else if (key == "WorkingDirectory") {
      const std::string dir = value.rfind('-', 0) == 0 ? value.substr(1) : value;
      unit.working_dir = mapIntoRoot(root, dir);
    } else if (key == "Environment") {
      for (const std::string& w : splitUnitWords(value))
        unit.environment.push_back(w);
    } else if (key == "StateDirectory") {
      for (const std::string& w : splitUnitWords(value))
        unit.state_dirs.push_back(root / "var/lib" / w);
    } else if (key == "TimeoutStartSec" || key == "TimeoutStopSec" || key == "WatchdogSec" ||
               key == "TimeoutSec") {
      const auto s = parseTimeSpan(value);
      if (!s) return {std::nullopt, where + "not a time span: " + value};
      if (key == "TimeoutStartSec" || key == "TimeoutSec") unit.start_timeout_s = *s;
      if (key == "TimeoutStopSec" || key == "TimeoutSec") unit.stop_timeout_s = *s;
      if (key == "WatchdogSec") unit.watchdog_s = *s;
    }
  }
  // The prefixes that change how systemd runs it (-, @, +, !, :) change
  // nothing here but the word.
  while (!exec_start.empty() && std::string("-@+!:").find(exec_start[0]) != std::string::npos)
    exec_start.erase(0, 1);
  for (const std::string& w : splitUnitWords(exec_start))
    unit.argv.push_back(mapIntoRoot(root, w));
  if (unit.argv.empty()) return {std::nullopt, file.string() + ": no ExecStart= in [Service]"};
  if (unit.argv[0].rfind(root.string() + "/", 0) != 0) {
    return {std::nullopt, file.string() + ": ExecStart= must start with an absolute path"};
  }
  return {unit, ""};
}

}  // namespace autochroma::flash_test
