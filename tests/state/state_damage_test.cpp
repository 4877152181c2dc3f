// A state directory with a damaged file: cut at every byte, or a bit flipped
// anywhere. Each case is reported in one line naming the file and the byte,
// the file is set aside in corrupt/ and never used, and what is still sound
// is used: the other colour, the parameters, the journal's other entries.
// The directory left behind opens cleanly the next time.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "state/journal.hpp"
#include "state/model_file.hpp"
#include "state/state_directory.hpp"
#include "state_test_support.hpp"

namespace autochroma::state {
namespace {

namespace fs = std::filesystem;
using testing::anyContains;
using testing::labIdentity;
using testing::readBytes;
using testing::recordOf;
using testing::writeBytes;

std::set<int> colorsOf(const RestoredState& r) {
  std::set<int> out;
  for (const auto& c : r.colors)
    out.insert(c.color);
  return out;
}

class StateDamageTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pristine_ = new std::string(testing::makeTempDir());
    RestoredState restored;
    auto state = StateDirectory::open(*pristine_, labIdentity(), false, restored);
    ASSERT_TRUE(state) << state.error();
    ASSERT_TRUE(
        state.value()->commitValidated(0, testing::greenGaussian(), recordOf(1, 5.5), {}, 1));
    ASSERT_TRUE(
        state.value()->commitValidated(1, testing::orangeHistogram(), recordOf(2, 9.0), {}, 2));
    ASSERT_TRUE(state.value()->saveParams("CL_TIME_S=20\n"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*pristine_);
    delete pristine_;
  }
  void SetUp() override { dir_ = testing::makeTempDir() + "/state"; }
  void TearDown() override { fs::remove_all(fs::path(dir_).parent_path()); }

  // A copy of the two-colour state, its file `relative` replaced by `bytes`.
  void stateWith(const std::string& relative, const std::vector<uint8_t>& bytes) {
    fs::remove_all(dir_);
    fs::copy(*pristine_, dir_, fs::copy_options::recursive);
    writeBytes(dir_ + "/" + relative, bytes);
  }
  std::vector<uint8_t> pristine(const std::string& relative) const {
    return readBytes(*pristine_ + "/" + relative);
  }
  // Opens; the damaged file must be named with a byte and set aside, and a
  // second open must find nothing more to say and restore the same colours.
  RestoredState openDamaged(const std::string& relative) {
    RestoredState restored;
    {
      auto state = StateDirectory::open(dir_, labIdentity(), false, restored);
      EXPECT_TRUE(state) << state.error();
    }
    // "FILE: byte N: ..." (the colour map's own format says "byte offset N").
    bool named = false;
    for (const std::string& n : restored.notices)
      named = named || (n.rfind(dir_ + "/" + relative + ": ", 0) == 0 &&
                        n.find("byte ") != std::string::npos);
    EXPECT_TRUE(named) << (restored.notices.empty() ? "no notice" : restored.notices.front());
    for (const std::string& n : restored.notices)
      EXPECT_EQ(n.find('\n'), std::string::npos) << n;
    std::string flat = relative;
    for (char& c : flat)
      if (c == '/') c = '_';
    EXPECT_TRUE(fs::exists(dir_ + "/corrupt/" + flat + ".1")) << relative;
    // Set aside, not left in place; a journal with sound entries is written
    // anew from them (the second open below finds it clean).
    if (relative != "journal.bin") {
      EXPECT_FALSE(fs::exists(dir_ + "/" + relative)) << "set aside, not left in place";
    }
    RestoredState again;
    auto reopened = StateDirectory::open(dir_, labIdentity(), false, again);
    EXPECT_TRUE(reopened);
    EXPECT_TRUE(again.notices.empty()) << again.notices.front();
    EXPECT_EQ(colorsOf(again), colorsOf(restored));
    return restored;
  }
  // Every colour restored is the one saved, byte for byte in its file.
  void expectRestoredUnchanged(const RestoredState& r) {
    for (const auto& c : r.colors) {
      const std::string file = c.color == 0 ? "models/green-0.bin" : "models/orange-1.bin";
      EXPECT_EQ(readBytes(dir_ + "/" + file), pristine(file)) << file;
    }
  }

  static std::string* pristine_;
  std::string dir_;
};
std::string* StateDamageTest::pristine_ = nullptr;

TEST_F(StateDamageTest, AJournalCutAtAnyByteKeepsOnlyItsWholeEntries) {
  const auto journal = pristine("journal.bin");
  const size_t entries_at = journal.size() - 2 * kJournalEntryBytes;
  for (size_t n = 0; n < journal.size(); ++n) {
    SCOPED_TRACE("journal cut to " + std::to_string(n) + " bytes");
    stateWith("journal.bin", {journal.begin(), journal.begin() + static_cast<long>(n)});
    const RestoredState r = openDamaged("journal.bin");
    const size_t whole = n < entries_at ? 0 : (n - entries_at) / kJournalEntryBytes;
    EXPECT_EQ(r.colors.size(), whole);
    if (whole == 1) {
      EXPECT_EQ(colorsOf(r), std::set<int>{0});
    }
    expectRestoredUnchanged(r);
    // The model no sound entry names is set aside, not deleted.
    if (whole < 2) {
      EXPECT_TRUE(fs::exists(dir_ + "/corrupt/models_orange-1.bin.1"));
    }
    ASSERT_TRUE(r.params_text) << "the parameters are a file of their own";
    EXPECT_EQ(readBytes(dir_ + "/params.bin"), pristine("params.bin"));
  }
}

TEST_F(StateDamageTest, AFlippedBitInTheJournalLosesAtMostTheColourOfItsEntry) {
  const auto journal = pristine("journal.bin");
  const size_t entries_at = journal.size() - 2 * kJournalEntryBytes;
  // One bit in every byte, its place in the byte moving along (each open
  // writes and fsyncs a journal: every bit would take a minute).
  for (size_t byte = 0; byte < journal.size(); ++byte) {
    const size_t bit = byte * 8 + byte % 8;
    SCOPED_TRACE("journal bit " + std::to_string(bit));
    std::vector<uint8_t> flipped = journal;
    flipped[bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
    stateWith("journal.bin", flipped);
    const RestoredState r = openDamaged("journal.bin");
    if (bit / 8 < entries_at) {
      EXPECT_TRUE(r.colors.empty()) << "a damaged header vouches for nothing";
    } else {
      const int lost = static_cast<int>((bit / 8 - entries_at) / kJournalEntryBytes);
      EXPECT_EQ(colorsOf(r), std::set<int>{1 - lost});
    }
    expectRestoredUnchanged(r);
  }
}

TEST_F(StateDamageTest, AModelCutAtAnyByteIsRelearntAndTheOtherColourKept) {
  const auto model = pristine("models/green-0.bin");
  const auto journal = pristine("journal.bin");
  for (size_t n = 0; n < model.size(); ++n) {
    SCOPED_TRACE("model cut to " + std::to_string(n) + " bytes");
    stateWith("models/green-0.bin", {model.begin(), model.begin() + static_cast<long>(n)});
    const RestoredState r = openDamaged("models/green-0.bin");
    EXPECT_EQ(colorsOf(r), std::set<int>{1});
    EXPECT_TRUE(anyContains(r.notices, "colour green will be learnt again"));
    expectRestoredUnchanged(r);
    // The journal keeps every entry and says green is no longer known.
    const auto now = readBytes(dir_ + "/journal.bin");
    ASSERT_EQ(now.size(), journal.size() + kJournalEntryBytes);
    EXPECT_TRUE(std::equal(journal.begin() + 20 + 33, journal.end(), now.begin() + 20 + 33));
  }
}

TEST_F(StateDamageTest, AFlippedBitInAModelIsRelearntAndTheOtherColourKept) {
  const auto model = pristine("models/orange-1.bin");
  for (size_t byte = 0; byte < model.size(); ++byte) {  // one bit in every byte, as above
    const size_t bit = byte * 8 + (byte * 3) % 8;
    SCOPED_TRACE("model bit " + std::to_string(bit));
    std::vector<uint8_t> flipped = model;
    flipped[bit / 8] ^= static_cast<uint8_t>(1U << (bit % 8));
    stateWith("models/orange-1.bin", flipped);
    const RestoredState r = openDamaged("models/orange-1.bin");
    EXPECT_EQ(colorsOf(r), std::set<int>{0});
    expectRestoredUnchanged(r);
  }
}

// Sound in itself, but not the model the journal validated (a copy from an
// older save, say): not trusted.
TEST_F(StateDamageTest, AModelThatIsNotTheOneTheJournalValidatedIsNotTrusted) {
  const ModelFileBytes other =
      serializeModelFile(testing::greenGaussian(), vision::ColorModelFacts{"orange"});
  stateWith("models/orange-1.bin", other.bytes);
  const RestoredState r = openDamaged("models/orange-1.bin");
  EXPECT_EQ(colorsOf(r), std::set<int>{0});
  EXPECT_TRUE(anyContains(r.notices, "journal entry 1 validated 'orange'"));
}

TEST_F(StateDamageTest, AMissingModelIsRelearnt) {
  stateWith("params.bin", pristine("params.bin"));
  fs::remove(dir_ + "/models/green-0.bin");
  RestoredState r;
  ASSERT_TRUE(StateDirectory::open(dir_, labIdentity(), false, r));
  EXPECT_EQ(colorsOf(r), std::set<int>{1});
  EXPECT_TRUE(
      anyContains(r.notices, dir_ + "/models/green-0.bin: missing, though journal entry 0"));
}

TEST_F(StateDamageTest, DamagedParametersAreSetAsideAndTheColoursKept) {
  auto params = pristine("params.bin");
  params.back() ^= 0x01;
  stateWith("params.bin", params);
  const RestoredState r = openDamaged("params.bin");
  EXPECT_FALSE(r.params_text);
  EXPECT_EQ(colorsOf(r), (std::set<int>{0, 1}));
  EXPECT_TRUE(anyContains(r.notices, "params.bin: byte 24: payload CRC-32"));
}

TEST_F(StateDamageTest, ADamagedColourMapIsSetAsideAndTheColoursKept) {
  stateWith("colormap.bin", {'A', 'C', 'C', 'O', 'L'});
  const RestoredState r = openDamaged("colormap.bin");
  EXPECT_EQ(colorsOf(r), (std::set<int>{0, 1}));
}

}  // namespace
}  // namespace autochroma::state
