// The diagrams in docs/ are generated from the machines themselves: a test
// compares each with what the machine writes now, or rewrites it when
// AUTOCHROMA_WRITE_DIAGRAMS is set (`make diagrams`).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace autochroma::testing {

inline std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void checkOrWriteDiagram(const std::string& generated, const std::string& path) {
  if (std::getenv("AUTOCHROMA_WRITE_DIAGRAMS") != nullptr) {
    std::ofstream(path) << generated;
    GTEST_SKIP() << "wrote " << path;
  }
  EXPECT_EQ(readTextFile(path), generated)
      << path << " is stale: run `make diagrams` and commit it";
}

}  // namespace autochroma::testing
