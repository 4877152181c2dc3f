#include "telemetry/param_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <span>
#include <sstream>
#include <utility>
#include <vector>

#include "base/atomic_file.hpp"

namespace autochroma::telemetry {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::string formatParamFile(const ParamTable& table) {
  std::string out = "# autochroma parameters: NAME=VALUE, one a line\n";
  for (size_t i = 0; i < table.size(); ++i) {
    const wire::ParamSpec& s = table.spec(i);
    out += s.name + "=" + wire::formatParamValue(s.type, table.value(i)) + "\n";
  }
  return out;
}

base::Status saveParamFile(const ParamTable& table, const std::string& path) {
  const std::string text = formatParamFile(table);
  return base::writeFileAtomically(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

base::Status applyParamText(ParamTable& table, const std::string& text, const std::string& source) {
  std::vector<std::pair<size_t, double>> values;
  std::istringstream lines(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(lines, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      return base::Error{where + "expected NAME=VALUE, got '" + line + "'"};
    const std::string name = trim(line.substr(0, eq));
    const std::string value_text = trim(line.substr(eq + 1));
    const auto index = table.find(name);
    if (!index) return base::Error{where + "unknown parameter '" + name + "'"};
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(value_text.c_str(), &end);
    if (value_text.empty() || *end != '\0' || errno == ERANGE)
      return base::Error{where + name + ": '" + value_text + "' is not a number"};
    if (auto ok = table.check(*index, value); !ok) return base::Error{where + ok.error()};
    values.emplace_back(*index, value);
  }
  for (const auto& [index, value] : values) {
    if (auto ok = table.set(index, value); !ok) return ok;
  }
  return base::Ok{};
}

base::Status loadParamFile(ParamTable& table, const std::string& path) {
  auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return applyParamText(table, text.value(), path);
}

}  // namespace autochroma::telemetry
