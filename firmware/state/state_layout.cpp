#include "state/state_layout.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace autochroma::state {
namespace {

bool plainChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

}  // namespace

std::string StateLayout::modelFile(const std::string& color, uint32_t sequence) {
  std::string name = color;
  for (char& c : name)
    if (!plainChar(c)) c = '_';
  return "models/" + name + "-" + std::to_string(sequence) + ".bin";
}

std::optional<uint32_t> modelFileSequence(const std::string& file_name) {
  constexpr std::string_view kSuffix = ".bin";
  if (file_name.size() <= kSuffix.size() || !file_name.ends_with(kSuffix)) return std::nullopt;
  const std::string stem = file_name.substr(0, file_name.size() - kSuffix.size());
  const auto dash = stem.find_last_of('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == stem.size()) return std::nullopt;
  uint64_t value = 0;
  for (size_t i = dash + 1; i < stem.size(); ++i) {
    if (stem[i] < '0' || stem[i] > '9') return std::nullopt;
    value = value * 10 + static_cast<uint64_t>(stem[i] - '0');
    if (value > UINT32_MAX) return std::nullopt;
  }
  return static_cast<uint32_t>(value);
}

bool isTemporaryFile(const std::string& file_name) {
  return file_name.find(".tmp.") != std::string::npos;
}

base::Expected<std::string> setAside(const StateLayout& layout, const std::string& relative) {
  std::error_code ec;
  std::filesystem::create_directories(layout.corruptDir(), ec);
  if (ec) return base::Error{"cannot create " + layout.corruptDir() + ": " + ec.message()};
  std::string flat = relative;
  for (char& c : flat)
    if (c == '/') c = '_';
  for (int n = 1;; ++n) {
    const std::string target = layout.corruptDir() + "/" + flat + "." + std::to_string(n);
    if (std::filesystem::exists(target, ec)) continue;
    std::filesystem::rename(layout.path(relative), target, ec);
    if (ec)
      return base::Error{"cannot move " + layout.path(relative) + " to " + target + ": " +
                         ec.message()};
    return target;
  }
}

}  // namespace autochroma::state
