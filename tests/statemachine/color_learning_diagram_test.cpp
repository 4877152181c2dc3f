// The diagrams in docs/ are generated from the machine itself; this fails when
// they are stale. Regenerate with `make diagrams`.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "color_learning/color_learning_machine.hpp"
#include "mocks/color_learning_context_mock.hpp"

namespace autochroma::color_learning {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void checkOrWrite(const std::string& generated, const std::string& path) {
  if (std::getenv("AUTOCHROMA_WRITE_DIAGRAMS") != nullptr) {
    std::ofstream(path) << generated;
    GTEST_SKIP() << "wrote " << path;
  }
  EXPECT_EQ(readFile(path), generated) << path << " is stale: run `make diagrams` and commit it";
}

TEST(ColorLearningDiagram, DocsAreCurrent) {
  ::testing::NiceMock<autochroma::testing::MockColorLearningContext> ctx;
  hal::ManualClock clock;
  const Machine machine(states(), transitions(), eventNames(), kIdle, ctx, clock);
  const std::string docs = std::string(AUTOCHROMA_SOURCE_DIR) + "/docs/";
  checkOrWrite(machine.toMermaid(), docs + "color_learning.mmd");
  checkOrWrite(machine.toGraphviz(), docs + "color_learning.dot");
}

}  // namespace
}  // namespace autochroma::color_learning
