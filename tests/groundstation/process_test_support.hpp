// Shared by the tests that run the real binaries: a small inline world, temp
// directories, and the colours of report.json and of the ground station's
// FINAL_STATE, read with the same pattern (the ground station prints the
// keys report.json uses, in its order).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "support/small_world.hpp"

namespace autochroma::groundstation::testing {

inline constexpr const char* kSmallWorld = autochroma::testing::kSmallWorld;

inline std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autochroma_gs_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline std::string writeSmallWorld(const std::string& dir) {
  const std::string path = dir + "/small.textproto";
  std::ofstream(path) << kSmallWorld;
  return path;
}

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ColorFacts {
  std::string model;
  double p_value = 0;
  bool valid = false;
  unsigned long long samples = 0;
  int attempts = 0;
};

inline std::map<std::string, ColorFacts> colorsIn(const std::string& json) {
  static const std::regex pattern(
      R"re(\{"name":"(\w+)","model":"(\w+)","p_value":([-0-9.eE+]+),"valid":(true|false),"samples":(\d+),"attempts":(-?\d+))re");
  std::map<std::string, ColorFacts> out;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    out[m[1]] = {m[2], std::stod(m[3]), m[4] == "true", std::stoull(m[5]), std::stoi(m[6])};
  }
  return out;
}

// The "vehicle" object of a FINAL_STATE line.
inline std::string vehiclePart(const std::string& final_state) {
  const size_t a = final_state.find("\"vehicle\":");
  const size_t b = final_state.find(",\"link\":");
  if (a == std::string::npos || b == std::string::npos) return {};
  return final_state.substr(a, b - a);
}

}  // namespace autochroma::groundstation::testing
