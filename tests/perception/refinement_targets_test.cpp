// Which objects a valid histogram is refined from (Algorithm 1 line 15 over
// more than one object), on corridor 1's world model.
#include "perception/refinement_targets.hpp"

#include <gtest/gtest.h>

#include <string>

#include "world/world_file.hpp"

namespace autochroma::perception {
namespace {

class RefinementTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto w =
        planning::loadWorld(std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/corridor1.textproto");
    ASSERT_TRUE(w) << w.error();
    world_ = planning::toWorldModel(w.value());
  }
  int region(const std::string& object) const {
    for (size_t i = 0; i < world_.regions.size(); ++i)
      if (world_.regions[i].object == object) return static_cast<int>(i);
    ADD_FAILURE() << "no region " << object;
    return -1;
  }
  planning::ColorIndex color(const std::string& name) const {
    for (size_t i = 0; i < world_.colors.size(); ++i)
      if (world_.colors[i] == name) return static_cast<planning::ColorIndex>(i);
    ADD_FAILURE() << "no colour " << name;
    return 0;
  }
  planning::WorldModel world_;
};

TEST_F(RefinementTest, YellowFromTheGoalGoesOnToTheBandsPinkNeeds) {
  // Near the yellow goal, on the left of the corridor: the left beacon's
  // yellow band is 1.5 m off, the right one's 2.0 m.
  const int goal = region("goal_yellow");
  const hal::Pose2D at_goal{-4.0, 0.5, 0.0};
  const std::vector<int> next = refinementCandidates(world_, color("yellow"), {{goal}}, at_goal);
  ASSERT_EQ(next.size(), 2U);
  EXPECT_EQ(next[0], region("beacon_py_yellow")) << "y = 0.85 is nearer y = 0.5";
  EXPECT_EQ(next[1], region("beacon_yp_yellow"));
  // Once one is tried, the other is left.
  const std::vector<int> tried{goal, next[0]};
  const std::vector<int> rest = refinementCandidates(world_, color("yellow"), tried, at_goal);
  ASSERT_EQ(rest.size(), 1U);
  EXPECT_EQ(rest[0], region("beacon_yp_yellow"));
}

TEST_F(RefinementTest, TheGoalItselfIsNoRefinementCandidate) {
  // Nothing needs yellow beside the goal: the walk there would add nothing
  // another colour waits for.
  const std::vector<int> next =
      refinementCandidates(world_, color("yellow"), {}, hal::Pose2D{0.0, 0.0, 0.0});
  for (int r : next)
    EXPECT_NE(r, region("goal_yellow"));
  EXPECT_EQ(next.size(), 2U);
}

TEST_F(RefinementTest, NoneForAColourNothingNeeds) {
  // The white poles stand under the bands, but no region needs white, and
  // the floor and walls of "ground" are sampled through their stations.
  EXPECT_TRUE(refinementCandidates(world_, color("white"), {}, {}).empty());
  EXPECT_TRUE(refinementCandidates(world_, color("ground"), {}, {}).empty());
}

TEST_F(RefinementTest, PinkGoesOnToTheOtherBeaconsPinkBands) {
  // Pink learnt from beacon_py's band: the other three pink bands each stand
  // on or under a band that needs pink, the nearest first.
  const int first = region("beacon_py_pink");
  const std::vector<int> next =
      refinementCandidates(world_, color("pink"), {{first}}, hal::Pose2D{-2.5, 0.3, 0.0});
  ASSERT_EQ(next.size(), 3U);
  EXPECT_EQ(next[0], region("beacon_yp_pink"));
}

}  // namespace
}  // namespace autochroma::perception
