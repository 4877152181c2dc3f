// The golden files of testdata/portability/ARCH/, written by
// portability_golden_writer on each architecture (docs/cross.md), and what
// the tests need to compare bytes with them.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace autochroma::portability {

// Every architecture whose files each test reads, wherever it runs.
inline const std::vector<std::string> kArchitectures = {"amd64", "arm64", "armhf"};

inline std::string goldenPath(const std::string& arch, const std::string& relative) {
  return std::string(AUTOCHROMA_SOURCE_DIR) + "/testdata/portability/" + arch + "/" + relative;
}

inline std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "" when equal, else where they first differ, for a failure message.
inline std::string firstDifference(const std::vector<uint8_t>& got,
                                   const std::vector<uint8_t>& want) {
  const auto [g, w] = std::mismatch(got.begin(), got.end(), want.begin(), want.end());
  if (g == got.end() && w == want.end()) return "";
  const auto at = static_cast<size_t>(g - got.begin());
  char detail[96];
  std::snprintf(detail, sizeof(detail), "first difference at byte %zu: 0x%02X vs 0x%02X", at,
                g == got.end() ? 0U : *g, w == want.end() ? 0U : *w);
  return std::to_string(got.size()) + " vs " + std::to_string(want.size()) + " bytes, " + detail;
}

// A copy of `bytes` that starts `offset` bytes past an 8-byte boundary, so a
// parser that casts instead of reading byte by byte reads misaligned fields
// (which UBSan reports, and strict-alignment ARM cores trap).
class Misaligned {
 public:
  Misaligned(const std::vector<uint8_t>& bytes, size_t offset) : storage_(bytes.size() + 16) {
    const auto address = reinterpret_cast<uintptr_t>(storage_.data());
    begin_ = ((8 - address % 8) % 8) + offset;
    std::copy(bytes.begin(), bytes.end(), storage_.begin() + static_cast<ptrdiff_t>(begin_));
    size_ = bytes.size();
  }
  const uint8_t* data() const { return storage_.data() + begin_; }
  size_t size() const { return size_; }

 private:
  std::vector<uint8_t> storage_;
  size_t begin_ = 0;
  size_t size_ = 0;
};

class TempDir {
 public:
  TempDir() {
    std::string pattern = ::testing::TempDir() + "portability-XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace autochroma::portability
