// `autochroma run --state-dir` through the real binary: what a user sees for
// --fresh with no directory, a state of another world, a damaged model, and
// a directory another firmware holds.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "integration/killable_child.hpp"
#include "learning/color_learner.hpp"
#include "state/state_directory.hpp"

namespace autochroma {
namespace {

namespace fs = std::filesystem;

struct Ran {
  int status = -1;
  std::vector<std::string> out;
  std::string err;
};

class StateCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "state-cli-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override { fs::remove_all(root_); }

  Ran run(const std::string& world, std::vector<std::string> extra) {
    std::vector<std::string> argv = {AUTOCHROMA_BINARY,
                                     "run",
                                     "--world",
                                     std::string(AUTOCHROMA_WORLDS_DIR) + "/" + world,
                                     "--skip-localization",
                                     "--out",
                                     root_ + "/out"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    testing::KillableChild child(argv, "", root_ + "/stderr.txt");
    Ran r;
    while (auto line = child.readLine(120.0))
      r.out.push_back(*line);
    r.status = child.waitForExit();
    std::ifstream in(root_ + "/stderr.txt");
    r.err.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return r;
  }
  // The lab's state with green validated (a model learnt from made-up pixels).
  void saveLabGreen() {
    const state::WorldIdentity lab{
        "lab",
        "gausshist",
        {"pink", "yellow", "blue", "orange", "red", "dark_blue", "white", "green", "black"}};
    state::RestoredState restored;
    auto dir = state::StateDirectory::open(stateDir(), lab, false, restored);
    ASSERT_TRUE(dir) << dir.error();
    std::vector<vision::Color3> pixels(200, vision::Color3{{90, 110, 100}});
    for (size_t i = 0; i < pixels.size(); ++i)
      pixels[i][0] = static_cast<uint8_t>(85 + i % 10);
    learning::ColorRecord record;
    record.attempts = 1;
    record.learnt_at_s = 5.0;
    ASSERT_TRUE(dir.value()->commitValidated(7, learning::learnGaussParams(pixels), record, {}, 1));
  }
  std::string stateDir() const { return root_ + "/state"; }
  static bool has(const std::vector<std::string>& lines, const std::string& text) {
    for (const std::string& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }

  std::string root_;
};

TEST_F(StateCliTest, FreshWithNoDirectoryIsAUsageError) {
  const Ran r = run("lab.textproto", {"--fresh"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "autochroma run: --fresh: no state directory to start over in (give --state-dir "
            "DIR)\n");
}

TEST_F(StateCliTest, AStateOfAnotherWorldIsRefusedInOneLine) {
  saveLabGreen();
  const auto journal = fs::file_size(stateDir() + "/journal.bin");
  const Ran r = run("corridor1.textproto", {"--state-dir", stateDir()});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("journal.bin: this state is of world 'lab'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pass --fresh to start over"), std::string::npos) << r.err;
  EXPECT_EQ(fs::file_size(stateDir() + "/journal.bin"), journal);
  EXPECT_FALSE(fs::exists(stateDir() + "/corrupt"));
}

// A damaged model is reported with its byte and set aside, the colour is
// learnt again, and the run goes on (stopped early here by --max-time).
TEST_F(StateCliTest, ADamagedModelIsReportedSetAsideAndRelearnt) {
  saveLabGreen();
  const std::string model = stateDir() + "/models/green-0.bin";
  fs::resize_file(model, fs::file_size(model) - 5);
  const Ran r = run("lab.textproto", {"--state-dir", stateDir(), "--max-time", "1"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "state: " + model + ": byte "));
  EXPECT_TRUE(has(r.out, "truncated"));
  EXPECT_TRUE(has(r.out, "colour green will be learnt again; set aside as " + stateDir() +
                             "/corrupt/models_green-0.bin.1"));
  EXPECT_TRUE(has(r.out, "state: nothing to resume in " + stateDir()));
  EXPECT_FALSE(fs::exists(model));
}

TEST_F(StateCliTest, ASavedColourIsResumedAndFreshStartsOver) {
  saveLabGreen();
  const Ran resumed = run("lab.textproto", {"--state-dir", stateDir(), "--max-time", "1"});
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(has(resumed.out,
                  "state: resumed 1/9 colours from " + stateDir() + " (journal 1 entries): green"));
  const Ran fresh = run("lab.textproto", {"--state-dir", stateDir(), "--fresh", "--max-time", "1"});
  EXPECT_EQ(fresh.status, 0) << fresh.err;
  EXPECT_TRUE(has(fresh.out, "state: --fresh: removed the state in " + stateDir()));
  EXPECT_TRUE(has(fresh.out, "state: starting over in " + stateDir() + " (--fresh)"));
}

// A robot description keeps a state by default (its state_dir); --state-dir
// puts it elsewhere. (The default directory itself is not written here.)
TEST_F(StateCliTest, ARobotDescriptionKeepsAStateWhereTheCommandLineSays) {
  const Ran r = run("lab.textproto",
                    {"--robot", std::string(AUTOCHROMA_SOURCE_DIR) + "/robots/sim-ers7.textproto",
                     "--state-dir", stateDir(), "--max-time", "1"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(has(r.out, "state: new state in " + stateDir()));
  EXPECT_TRUE(fs::exists(stateDir() + "/params.bin"));
}

TEST_F(StateCliTest, ADirectoryThatIsAFileIsAnError) {
  std::ofstream(root_ + "/file") << "x";
  const Ran r = run("lab.textproto", {"--state-dir", root_ + "/file"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("autochroma run: --state-dir: cannot create " + root_ + "/file/models"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace autochroma
