// What the state directory's tests share: a fresh directory per test, a
// world identity, two small models (a Gaussian and a histogram), and file
// helpers to damage what the directory wrote.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "learning/color_learner.hpp"
#include "learning/color_ledger.hpp"
#include "state/journal.hpp"
#include "vision/color_model.hpp"

namespace autochroma::state::testing {

inline std::string makeTempDir() {
  std::string pattern = ::testing::TempDir() + "state-test-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) return "";
  return pattern;
}

inline WorldIdentity labIdentity() {
  return {"lab", "gausshist", {"green", "orange", "pink"}};
}

inline std::vector<vision::Color3> samplesAround(vision::Color3 c, int n) {
  std::vector<vision::Color3> out;
  for (int i = 0; i < n; ++i) {
    vision::Color3 s = c;
    s[0] = static_cast<uint8_t>(c[0] + (i % 7) - 3);
    s[1] = static_cast<uint8_t>(c[1] + (i % 5) - 2);
    s[2] = static_cast<uint8_t>(c[2] + (i % 3) - 1);
    out.push_back(s);
  }
  return out;
}

inline vision::ColorModel greenGaussian() {
  return learning::learnGaussParams(samplesAround({{120, 90, 80}}, 300));
}

inline vision::ColorModel orangeHistogram() {
  return learning::learnHistVals(samplesAround({{140, 80, 190}}, 400), {});
}

inline learning::ColorRecord recordOf(int attempts, double learnt_at_s) {
  learning::ColorRecord r;
  r.p_value = 0.125;
  r.samples = 300;
  r.attempts = attempts;
  r.refinements = 0;
  r.learnt_at_s = learnt_at_s;
  return r;
}

inline std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

inline size_t filesIn(const std::string& dir) {
  std::error_code ec;
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    n += e.is_regular_file() ? 1 : 0;
  return n;
}

inline bool anyContains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace autochroma::state::testing
