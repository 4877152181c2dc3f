#include "world/check.hpp"

#include <array>
#include <charconv>

namespace autochroma::planning::detail {

std::string fmt(double v) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

std::string at(const std::string& field, int i) {
  return field + "[" + std::to_string(i) + "]";
}

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 63) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string objectName(int i, const world::Object& o) {
  return at("objects", i) + " \"" + o.label() + "\"";
}

}  // namespace autochroma::planning::detail
