// The diagrams in docs/ are generated from the machine itself; this fails when
// they are stale. Regenerate with `make diagrams`.
#include <gtest/gtest.h>

#include <string>

#include "color_learning/color_learning_machine.hpp"
#include "mocks/color_learning_context_mock.hpp"
#include "support/diagram_check.hpp"

namespace autochroma::color_learning {
namespace {

TEST(ColorLearningDiagram, DocsAreCurrent) {
  ::testing::NiceMock<autochroma::testing::MockColorLearningContext> ctx;
  hal::ManualClock clock;
  const Machine machine(states(), transitions(), eventNames(), kIdle, ctx, clock);
  const std::string docs = std::string(AUTOCHROMA_SOURCE_DIR) + "/docs/";
  autochroma::testing::checkOrWriteDiagram(machine.toMermaid(), docs + "color_learning.mmd");
  autochroma::testing::checkOrWriteDiagram(machine.toGraphviz(), docs + "color_learning.dot");
}

}  // namespace
}  // namespace autochroma::color_learning
