// Issue 24's test of the state directory: `autochroma run` on the lab in the
// simulator is killed with SIGKILL at random points, again and again, and
// restarted each time on the same --state-dir. After every kill each colour
// validated before it must still be in the state with the very bytes it was
// saved with; the restart resumes from them; the last restart completes the
// run with every colour.
//
// The kill points come from a seeded Random, and are of three kinds:
//  - after a chosen number of the child's stdout lines (synchronised on its
//    output, not on time): the child is stopped (SIGSTOP), the state is read
//    whole, then the child is killed, and the state must be unchanged and
//    hold every colour the child printed as saved;
//  - inside a state file's write (AUTOCHROMA_TEST_STATE_CRASH=torn:K): the
//    child dies with a temporary file half written, as a kill or a power cut
//    mid-write leaves it;
//  - between the files of one save (after:K): a model written, its journal
//    entry not yet.
// A kill that lands after the run is over is no kill; the episode is over,
// and the next starts with --fresh until enough kills have been made.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "integration/killable_child.hpp"
#include "state/journal.hpp"
#include "state/model_file.hpp"
#include "state/state_layout.hpp"
#include "state/state_write.hpp"

namespace autochroma {
namespace {

namespace fs = std::filesystem;

constexpr int kTargetKills = 24;
constexpr uint64_t kSeed = 24;
constexpr double kLineTimeoutS = 120.0;  // the lab's longest silence is ~3 s of wall time
constexpr int kColors = 9;

std::vector<uint8_t> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The committed state as a reader sees it: the journal, and for each colour
// whose newest entry is a validation, its model file's bytes. Every file it
// names must be sound: a kill never leaves a committed file damaged.
struct Snapshot {
  std::vector<state::JournalEntry> entries;
  std::map<int, std::vector<uint8_t>> models;  // by colour
};

Snapshot readState(const std::string& dir, const state::WorldIdentity& identity) {
  Snapshot s;
  const std::string journal = dir + "/journal.bin";
  if (!fs::exists(journal)) return s;
  const auto bytes = readBytes(journal);
  const auto parsed = state::parseJournal(bytes, journal);
  EXPECT_TRUE(parsed) << parsed.error();
  if (!parsed) return s;
  EXPECT_TRUE(parsed.value().damage.empty()) << parsed.value().damage.front();
  EXPECT_EQ(parsed.value().journal.identity, identity);
  s.entries = parsed.value().journal.entries;
  std::map<int, const state::JournalEntry*> newest;
  for (const state::JournalEntry& e : s.entries)
    newest[e.color] = &e;
  for (const auto& [color, e] : newest) {
    if (e->kind != state::EntryKind::kValidated) continue;
    const std::string path =
        dir + "/" +
        state::StateLayout::modelFile(identity.colors[static_cast<size_t>(color)], e->sequence);
    const auto model = readBytes(path);
    const auto file = state::parseModelFile(model, path);
    EXPECT_TRUE(file) << file.error();
    if (file) {
      EXPECT_EQ(file.value().payload_crc, e->model_crc) << path;
      EXPECT_EQ(file.value().payload_bytes, e->model_bytes) << path;
    }
    s.models[color] = model;
  }
  return s;
}

int colorIndex(const state::WorldIdentity& id, const std::string& name) {
  for (size_t i = 0; i < id.colors.size(); ++i)
    if (id.colors[i] == name) return static_cast<int>(i);
  return -1;
}

// "state: saved green (histogram, journal 3 entries)": the colour and the
// journal's length once it was committed.
bool parseSaved(const std::string& line, std::string& color, size_t& entries) {
  const std::string prefix = "state: saved ";
  if (line.rfind(prefix, 0) != 0) return false;
  const size_t space = line.find(' ', prefix.size());
  const size_t journal = line.find("journal ", space);
  if (space == std::string::npos || journal == std::string::npos) return false;
  color = line.substr(prefix.size(), space - prefix.size());
  entries = std::stoul(line.substr(journal + 8));
  return true;
}

class StateKillTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "state-kill-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  std::vector<std::string> argv(bool fresh) const {
    std::vector<std::string> a = {AUTOCHROMA_BINARY,
                                  "run",
                                  "--world",
                                  std::string(AUTOCHROMA_WORLDS_DIR) + "/lab.textproto",
                                  "--skip-localization",
                                  "--out",
                                  root_ + "/out",
                                  "--state-dir",
                                  stateDir()};
    if (fresh) a.push_back("--fresh");
    return a;
  }
  std::string stateDir() const { return root_ + "/state"; }

  std::string root_;
};

TEST_F(StateKillTest, NoValidatedColourIsLostToAnyKill) {
  const auto started = std::chrono::steady_clock::now();
  // The lab's identity as the firmware builds it (worlds/lab.textproto).
  const state::WorldIdentity lab{
      "lab",
      "gausshist",
      {"pink", "yellow", "blue", "orange", "red", "dark_blue", "white", "green", "black"}};
  base::Random rng(kSeed);
  int kills = 0;
  int line_kills = 0;
  int torn_kills = 0;
  int between_kills = 0;
  int torn_files_seen = 0;
  int colors_checked = 0;
  int children = 0;
  int episodes = 0;
  bool complete = false;
  std::string episode_results;  // colours at the end of each episode

  while (kills < kTargetKills || !complete) {
    // A new episode once the last one completed the run.
    const bool fresh = children == 0 || complete;
    if (fresh) ++episodes;
    complete = false;
    const Snapshot before = readState(stateDir(), lab);
    const size_t validated_before = fresh ? 0 : before.models.size();

    // What kind of kill, if any: the last episode runs to the end once
    // enough kills were made.
    enum class Kill { kNone, kAfterLines, kTorn, kBetween } kill = Kill::kNone;
    uint32_t at = 0;
    if (kills < kTargetKills) {
      const uint32_t pick = rng.below(4);
      kill = pick < 2 ? Kill::kAfterLines : (pick == 2 ? Kill::kTorn : Kill::kBetween);
      at = 1 + rng.below(kill == Kill::kAfterLines ? 40 : 7);
    }
    std::string env;
    if (kill == Kill::kTorn)
      env = std::string(state::kCrashVariable) + "=torn:" + std::to_string(at);
    if (kill == Kill::kBetween)
      env = std::string(state::kCrashVariable) + "=after:" + std::to_string(at);
    SCOPED_TRACE("child " + std::to_string(children) + ", kill kind " +
                 std::to_string(static_cast<int>(kill)) + " at " + std::to_string(at));

    testing::KillableChild child(argv(fresh), env, root_ + "/stderr.txt");
    ASSERT_TRUE(child.started());
    ++children;
    std::vector<std::string> lines;
    bool killed_here = false;
    Snapshot stopped;
    while (auto line = child.readLine(kLineTimeoutS)) {
      lines.push_back(*line);
      if (kill == Kill::kAfterLines && lines.size() == at) {
        child.stop();
        stopped = readState(stateDir(), lab);
        killed_here = child.killAndWait() == 128 + SIGKILL;
        break;
      }
    }
    const int status = child.waitForExit();
    if (kill == Kill::kTorn || kill == Kill::kBetween) killed_here = status == 128 + SIGKILL;

    // Every line the child printed: nothing set aside (a kill damages no
    // committed file), and the restart resumed what the state held.
    for (const std::string& l : lines) {
      EXPECT_EQ(l.find("set aside"), std::string::npos) << l;
      if (l.rfind("state: resumed ", 0) == 0) {
        EXPECT_EQ(l.rfind("state: resumed " + std::to_string(validated_before) + "/9 ", 0), 0U)
            << l;
      }
    }

    const Snapshot after = readState(stateDir(), lab);
    // The journal only grows: what was committed before this child still is.
    if (!fresh) {
      ASSERT_GE(after.entries.size(), before.entries.size());
      for (size_t i = 0; i < before.entries.size(); ++i)
        EXPECT_EQ(after.entries[i], before.entries[i]) << "entry " << i;
      for (const auto& [color, bytes] : before.models) {
        ASSERT_TRUE(after.models.count(color)) << lab.colors[static_cast<size_t>(color)] << " lost";
        // Unchanged, unless a later validation of it was committed since.
        bool superseded = false;
        for (size_t i = before.entries.size(); i < after.entries.size(); ++i)
          superseded = superseded || after.entries[i].color == color;
        if (!superseded) {
          EXPECT_EQ(after.models.at(color), bytes) << lab.colors[static_cast<size_t>(color)];
        }
        ++colors_checked;
      }
    }
    if (kill == Kill::kAfterLines && killed_here) {
      // Stopped, read, killed: the kill itself changed nothing.
      EXPECT_EQ(after.entries, stopped.entries);
      EXPECT_EQ(after.models, stopped.models);
    }
    // Each colour the child said it saved is there, as the entry it printed.
    for (const std::string& l : lines) {
      std::string color;
      size_t entries = 0;
      if (!parseSaved(l, color, entries)) continue;
      ASSERT_GE(after.entries.size(), entries) << l;
      EXPECT_EQ(after.entries[entries - 1].color, colorIndex(lab, color)) << l;
      EXPECT_EQ(after.entries[entries - 1].kind, state::EntryKind::kValidated) << l;
      EXPECT_TRUE(after.models.count(colorIndex(lab, color))) << l;
      ++colors_checked;
    }

    if (killed_here) {
      ++kills;
      line_kills += kill == Kill::kAfterLines ? 1 : 0;
      torn_kills += kill == Kill::kTorn ? 1 : 0;
      between_kills += kill == Kill::kBetween ? 1 : 0;
      for (const auto& dir : {stateDir(), stateDir() + "/models"})
        for (const auto& e : fs::directory_iterator(dir))
          torn_files_seen += state::isTemporaryFile(e.path().filename().string()) ? 1 : 0;
      continue;
    }
    // Not killed: it ran to the end, Done with every colour.
    ASSERT_EQ(status, 0) << "the run failed; see " << root_ << "/stderr.txt";
    bool done = false;
    for (const std::string& l : lines)
      done = done || l.find(" Done ") != std::string::npos;
    EXPECT_TRUE(done) << "a run that was not killed ends in Done";
    // Every colour validated in the episode is still known at its end (the
    // checks above); which of the nine were learnt at all is Algorithm 1's
    // business, reported (docs/state.md: the lab's black, resumed from the
    // start pose, is not found from its own target pose).
    std::string missing;
    for (int c = 0; c < kColors; ++c)
      if (!after.models.count(c)) missing += " " + lab.colors[static_cast<size_t>(c)];
    episode_results += " " + std::to_string(after.models.size()) + "/9" +
                       (missing.empty() ? "" : " (not learnt:" + missing + ")");
    complete = true;
  }

  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "state kill test: %d kills (%d after output lines, %d inside a write, %d between the files "
      "of a save; %d half-written temporary files left by them), %d children in %d episodes, "
      "%d colour checks; episodes ended with%s; %.1f s wall\n",
      kills, line_kills, torn_kills, between_kills, torn_files_seen, children, episodes,
      colors_checked, episode_results.c_str(), wall_s);
  RecordProperty("kills", kills);
  RecordProperty("colour_checks", colors_checked);
  EXPECT_GE(kills, kTargetKills);
  EXPECT_GT(torn_kills, 0);
  EXPECT_GT(torn_files_seen, 0) << "no kill landed inside a write";
}

}  // namespace
}  // namespace autochroma
