// Opening and saving a state directory when nothing is damaged: what is
// saved comes back, a save cut short leaves nothing that is used, --fresh
// starts over, a state of another world is refused untouched, and two
// firmwares cannot share a directory.
#include "state/state_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "state/model_file.hpp"
#include "state_test_support.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma::state {
namespace {

namespace fs = std::filesystem;
using testing::anyContains;
using testing::labIdentity;
using testing::readBytes;
using testing::recordOf;

class StateDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = testing::makeTempDir();
    ASSERT_FALSE(dir.empty());
  }
  void TearDown() override { fs::remove_all(dir); }

  std::unique_ptr<StateDirectory> open(RestoredState& restored, bool fresh = false,
                                       const WorldIdentity& id = labIdentity()) {
    auto opened = StateDirectory::open(dir, id, fresh, restored);
    EXPECT_TRUE(opened) << opened.error();
    return opened ? std::move(opened).value() : nullptr;
  }

  // green (a Gaussian) and orange (a histogram) validated, params saved.
  void saveTwoColours() {
    RestoredState restored;
    auto state = open(restored);
    ASSERT_TRUE(state);
    ASSERT_TRUE(state->commitValidated(0, testing::greenGaussian(), recordOf(1, 5.5), {}, 100));
    ASSERT_TRUE(state->commitValidated(1, testing::orangeHistogram(), recordOf(2, 9.25),
                                       {1.5, -0.5, 0.25}, 101));
    ASSERT_TRUE(state->saveParams("CL_TIME_S=20\n"));
  }

  std::string dir;
};

TEST_F(StateDirectoryTest, ANewDirectoryIsMadeAndHoldsNothing) {
  dir += "/nested/state";
  RestoredState restored;
  auto state = open(restored);
  ASSERT_TRUE(state);
  EXPECT_TRUE(restored.colors.empty());
  EXPECT_TRUE(restored.notices.empty());
  EXPECT_FALSE(restored.params_text);
  EXPECT_TRUE(fs::is_directory(dir + "/models"));
}

TEST_F(StateDirectoryTest, WhatIsSavedComesBackWithItsRecords) {
  saveTwoColours();
  EXPECT_TRUE(fs::exists(dir + "/models/green-0.bin"));
  EXPECT_TRUE(fs::exists(dir + "/models/orange-1.bin"));
  RestoredState restored;
  auto state = open(restored);
  ASSERT_TRUE(state);
  EXPECT_TRUE(restored.notices.empty()) << restored.notices.front();
  EXPECT_EQ(restored.journal_entries, 2U);
  ASSERT_EQ(restored.colors.size(), 2U);
  EXPECT_EQ(restored.colors[0].color, 0);
  EXPECT_TRUE(std::holds_alternative<vision::GaussianModel>(restored.colors[0].model));
  EXPECT_EQ(restored.colors[0].record, recordOf(1, 5.5));
  EXPECT_EQ(restored.colors[1].color, 1);
  EXPECT_TRUE(std::holds_alternative<vision::HistogramModel>(restored.colors[1].model));
  EXPECT_EQ(restored.colors[1].record, recordOf(2, 9.25));
  ASSERT_TRUE(restored.params_text);
  EXPECT_EQ(*restored.params_text, "CL_TIME_S=20\n");
  // The first colour of a resumed run is planned from the last validation.
  ASSERT_TRUE(restored.plan_from);
  EXPECT_EQ(restored.plan_from->x_m, 1.5);
  EXPECT_EQ(restored.plan_from->y_m, -0.5);
  EXPECT_EQ(restored.plan_from->theta_rad, 0.25);
  // The restored model, saved as before, is the same bytes as the file.
  vision::ColorModelFacts facts{"orange", 0.125, 300, true, 2, 9.25};
  EXPECT_EQ(serializeModelFile(restored.colors[1].model, facts).bytes,
            readBytes(dir + "/models/orange-1.bin"));
}

TEST_F(StateDirectoryTest, ANewerValidationReplacesTheModelFileAndAForgottenColourIsNotRestored) {
  saveTwoColours();
  {
    RestoredState restored;
    auto state = open(restored);
    ASSERT_TRUE(state);
    ASSERT_TRUE(state->commitValidated(1, testing::orangeHistogram(), recordOf(3, 20.0), {}, 102));
    EXPECT_FALSE(fs::exists(dir + "/models/orange-1.bin")) << "the older model is removed";
    EXPECT_TRUE(fs::exists(dir + "/models/orange-2.bin"));
    ASSERT_TRUE(state->commitForgotten(0, 103));
    EXPECT_FALSE(fs::exists(dir + "/models/green-0.bin"));
  }
  RestoredState restored;
  auto state = open(restored);
  ASSERT_TRUE(state);
  EXPECT_TRUE(restored.notices.empty());
  EXPECT_EQ(restored.journal_entries, 4U);
  ASSERT_EQ(restored.colors.size(), 1U);
  EXPECT_EQ(restored.colors[0].color, 1);
  EXPECT_EQ(restored.colors[0].record.attempts, 3);
}

// What a kill leaves between the files of one save: a temporary file, or a
// model file whose journal entry was never committed. Neither is used, both
// are removed, and the colours committed before are all there.
TEST_F(StateDirectoryTest, ASaveCutShortLeavesNothingThatIsUsed) {
  saveTwoColours();
  testing::writeBytes(dir + "/journal.bin.tmp.Ab12Cd", {1, 2, 3});
  testing::writeBytes(dir + "/models/pink-2.bin.tmp.Xy34Zw", {4, 5});
  const ModelFileBytes uncommitted = serializeModelFile(testing::greenGaussian(), {"pink"});
  testing::writeBytes(dir + "/models/pink-2.bin", uncommitted.bytes);
  RestoredState restored;
  auto state = open(restored);
  ASSERT_TRUE(state);
  EXPECT_EQ(restored.colors.size(), 2U);
  EXPECT_TRUE(anyContains(restored.notices, "removed 2 unfinished temporary file(s)"));
  EXPECT_TRUE(anyContains(restored.notices, "removed 1 model file(s) no journal entry names"));
  EXPECT_FALSE(fs::exists(dir + "/models/pink-2.bin"));
  EXPECT_FALSE(fs::exists(dir + "/journal.bin.tmp.Ab12Cd"));
  EXPECT_EQ(testing::filesIn(dir + "/models"), 2U);
  // The next save of pink takes sequence 2 and is committed normally.
  ASSERT_TRUE(state->commitValidated(2, testing::greenGaussian(), recordOf(1, 30.0), {}, 104));
  EXPECT_TRUE(fs::exists(dir + "/models/pink-2.bin"));
}

TEST_F(StateDirectoryTest, FreshStartsOverAndKeepsWhatWasSetAside) {
  saveTwoColours();
  fs::create_directories(dir + "/corrupt");
  testing::writeBytes(dir + "/corrupt/journal.bin.1", {9});
  RestoredState restored;
  auto state = open(restored, /*fresh=*/true);
  ASSERT_TRUE(state);
  EXPECT_TRUE(restored.fresh);
  EXPECT_TRUE(restored.colors.empty());
  EXPECT_FALSE(restored.params_text);
  EXPECT_TRUE(anyContains(restored.notices, "--fresh: removed the state in"));
  EXPECT_FALSE(fs::exists(dir + "/journal.bin"));
  EXPECT_EQ(testing::filesIn(dir + "/models"), 0U);
  EXPECT_TRUE(fs::exists(dir + "/corrupt/journal.bin.1"));
}

TEST_F(StateDirectoryTest, AStateOfAnotherWorldIsRefusedAndLeftAsItWas) {
  saveTwoColours();
  const auto journal = readBytes(dir + "/journal.bin");
  for (WorldIdentity other : {WorldIdentity{"corridor1", "gausshist", {"green", "orange", "pink"}},
                              WorldIdentity{"lab", "allhist", {"green", "orange", "pink"}},
                              WorldIdentity{"lab", "gausshist", {"green", "orange"}}}) {
    RestoredState restored;
    auto opened = StateDirectory::open(dir, other, false, restored);
    ASSERT_FALSE(opened);
    EXPECT_EQ(opened.error(), dir +
                                  "/journal.bin: this state is of world 'lab', model gausshist, "
                                  "colours green,orange,pink, and this run is of " +
                                  describe(other) + ": pass --fresh to start over in " + dir +
                                  ", or --state-dir for another directory");
    EXPECT_EQ(readBytes(dir + "/journal.bin"), journal);
    EXPECT_FALSE(fs::exists(dir + "/corrupt"));
  }
  RestoredState restored;
  EXPECT_TRUE(open(restored));
  EXPECT_EQ(restored.colors.size(), 2U);
}

TEST_F(StateDirectoryTest, TwoFirmwaresCannotHoldOneDirectory) {
  RestoredState first_restored;
  auto first = open(first_restored);
  ASSERT_TRUE(first);
  RestoredState second_restored;
  auto second = StateDirectory::open(dir, labIdentity(), false, second_restored);
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().find("is in use by another autochroma"), std::string::npos)
      << second.error();
  first.reset();
  EXPECT_TRUE(StateDirectory::open(dir, labIdentity(), false, second_restored));
}

TEST_F(StateDirectoryTest, TheColourMapIsSavedForSegment) {
  RestoredState restored;
  auto state = open(restored);
  ASSERT_TRUE(state);
  vision::ColorMap map(vision::Quantizer{}, labIdentity().colors);
  ASSERT_TRUE(state->saveColorMap(map));
  EXPECT_TRUE(vision::loadColorMap(dir + "/colormap.bin"));
}

TEST_F(StateDirectoryTest, ADirectoryThatCannotBeMadeIsAnError) {
  testing::writeBytes(dir + "/file", {1});
  RestoredState restored;
  auto opened = StateDirectory::open(dir + "/file/state", labIdentity(), false, restored);
  ASSERT_FALSE(opened);
  EXPECT_NE(opened.error().find("cannot create " + dir + "/file/state/models"), std::string::npos)
      << opened.error();
}

}  // namespace
}  // namespace autochroma::state
