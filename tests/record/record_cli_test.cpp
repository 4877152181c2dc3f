// `autochroma run --record` and `autochroma replay` through the real binary
// on short simulated runs of the lab: the replay prints the run's state
// lines and writes its colour map byte for byte; a changed odometry value
// makes it report a divergence; a recording cut by a crash replays up to its
// last whole cycle; a log holds several runs; bad logs are one-line errors.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "log/log_reader.hpp"
#include "log/log_writer.hpp"

#ifndef AUTOCHROMA_BINARY
#error "AUTOCHROMA_BINARY must name the autochroma executable"
#endif

namespace autochroma {
namespace {

namespace fs = std::filesystem;
namespace hl = hal_log;
using ::testing::HasSubstr;

struct Ran {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The state lines `run` and `replay` print: "   12.5 s  Learning > ...".
std::vector<std::string> stateLines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    const size_t s = line.find(" s  ");
    if (s != std::string::npos && s <= 7 && line.find("Learning") != std::string::npos)
      lines.push_back(line);
  }
  return lines;
}

class RecordReplayCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "autochroma_record_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  Ran run(const std::vector<std::string>& args) const {
    std::string command = "cd '" + dir_.string() + "' && '" AUTOCHROMA_BINARY "'";
    for (const std::string& a : args)
      command += " '" + a + "'";
    command += " >'" + path("stdout.txt") + "' 2>'" + path("stderr.txt") + "'";
    const int status = std::system(command.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(path("stdout.txt")),
            readText(path("stderr.txt"))};
  }
  // A short run of the lab recorded to `log`, its outputs in `out`.
  Ran record(const std::string& log, const std::string& out, int seconds,
             std::vector<std::string> more = {}) const {
    std::vector<std::string> args = {"run",
                                     "--world",
                                     AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto",
                                     "--out",
                                     path(out),
                                     "--max-time",
                                     std::to_string(seconds),
                                     "--skip-localization",
                                     "--record",
                                     path(log)};
    args.insert(args.end(), more.begin(), more.end());
    return run(args);
  }

  fs::path dir_;
};

TEST_F(RecordReplayCli, AReplayOfASimRunHasItsTransitionsAndItsColourMap) {
  const Ran recorded = record("lab.log", "run", 20);
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  EXPECT_THAT(recorded.out, HasSubstr("record: " + path("lab.log") + " (new)"));
  EXPECT_THAT(recorded.out, HasSubstr("MB per second of robot time"));
  const Ran replayed = run({"replay", path("lab.log"), "--out", path("replay")});
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err << replayed.out;
  EXPECT_EQ(replayed.err, "");
  const auto lines = stateLines(recorded.out);
  ASSERT_GT(lines.size(), 10U) << recorded.out;
  EXPECT_EQ(stateLines(replayed.out), lines);
  const std::string map = readText(path("run/colormap.bin"));
  ASSERT_FALSE(map.empty());
  EXPECT_EQ(readText(path("replay/colormap.bin")), map);
  EXPECT_THAT(replayed.out, HasSubstr("identical to the recording's"));
  const std::string report = readText(path("replay/report.json"));
  EXPECT_THAT(report, HasSubstr("\"identical\":true"));
  EXPECT_THAT(report, HasSubstr("\"recording_cut\":false"));
}

// Copies a log record by record, chunk by chunk, letting `edit` change any.
void rewrite(const std::string& from, const std::string& to,
             const std::function<void(uint64_t, hl::Record&)>& edit) {
  auto reader = hl::LogReader::open(from).value();
  auto writer = hl::LogWriter::open(to).value();
  hl::RecordPlace place;
  uint64_t chunk = 0;
  while (hl::Record* r = reader.next(&place)) {
    if (place.chunk_index != chunk) writer->endChunk();
    chunk = place.chunk_index;
    edit(place.index, *r);
    writer->append(*r);
  }
  ASSERT_TRUE(writer->close().ok());
}

TEST_F(RecordReplayCli, AChangedOdometryValueIsReportedAsADivergence) {
  ASSERT_EQ(record("lab.log", "run", 6).exit_code, 0);
  uint64_t changed = 0;
  int odometry = 0;
  rewrite(path("lab.log"), path("tampered.log"), [&](uint64_t index, hl::Record& r) {
    if (auto* o = std::get_if<hl::OdometryRead>(&r.body); o != nullptr && ++odometry == 90) {
      o->value.dx_m += 0.01;
      changed = index;
    }
  });
  ASSERT_GT(changed, 0U);
  // An untouched copy replays: the rewrite itself changes nothing.
  rewrite(path("lab.log"), path("copy.log"), [](uint64_t, hl::Record&) {});
  EXPECT_EQ(run({"replay", path("copy.log"), "--out", path("copy")}).exit_code, 0);

  const Ran replayed = run({"replay", path("tampered.log"), "--out", path("replay")});
  EXPECT_EQ(replayed.exit_code, 1);
  EXPECT_THAT(replayed.err,
              HasSubstr("autochroma replay: " + path("tampered.log") + ": diverged at record "));
  EXPECT_THAT(replayed.err, HasSubstr("the firmware gave walk("));
  EXPECT_EQ(std::count(replayed.err.begin(), replayed.err.end(), '\n'), 1) << replayed.err;
  // Not silently on: no outputs, and the diverging record comes after the change.
  EXPECT_FALSE(fs::exists(path("replay/colormap.bin")));
  const size_t at = replayed.err.find("diverged at record ") + 19;
  EXPECT_GT(std::stoull(replayed.err.substr(at)), changed) << replayed.err;
}

TEST_F(RecordReplayCli, ARecordingCutByACrashReplaysUpToItsLastWholeCycle) {
  const Ran recorded = record("lab.log", "run", 8);
  ASSERT_EQ(recorded.exit_code, 0);
  const std::string whole = readText(path("lab.log"));
  // Cut at 60 %: inside some chunk, as a power cut leaves it.
  std::ofstream(path("cut.log"), std::ios::binary)
      .write(whole.data(), static_cast<std::streamsize>(whole.size() * 6 / 10));
  const Ran replayed = run({"replay", path("cut.log"), "--out", path("replay")});
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_THAT(replayed.out, HasSubstr("; stops at " + path("cut.log") + ": byte "));
  EXPECT_THAT(replayed.out, HasSubstr("has no end record (the recording was cut)"));
  const auto all = stateLines(recorded.out);
  const auto some = stateLines(replayed.out);
  ASSERT_FALSE(some.empty());
  ASSERT_LT(some.size(), all.size());
  EXPECT_EQ(some, std::vector<std::string>(all.begin(), all.begin() + some.size()));
  EXPECT_THAT(readText(path("replay/report.json")), HasSubstr("\"recording_cut\":true"));
}

TEST_F(RecordReplayCli, ALogTakesMoreRunsAndReplaysEachWhateverItsFrameEncoding) {
  ASSERT_EQ(record("lab.log", "one", 3).exit_code, 0);
  // The second run's frames deflated: one log may mix encodings.
  const Ran second = record("lab.log", "two", 3, {"--seed", "2", "--record-compress"});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_THAT(second.out, HasSubstr("appending after 1 run"));
  const Ran replayed = run({"replay", path("lab.log"), "--run", "2", "--out", path("replay")});
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_THAT(replayed.out, HasSubstr(": 2 runs, "));
  EXPECT_THAT(replayed.out, HasSubstr("seed 2"));
  EXPECT_EQ(stateLines(replayed.out), stateLines(second.out));
  EXPECT_EQ(readText(path("replay/colormap.bin")), readText(path("two/colormap.bin")));
  const Ran third = run({"replay", path("lab.log"), "--run", "3"});
  EXPECT_EQ(third.exit_code, 2);
  EXPECT_THAT(third.err, HasSubstr("holds 2 run(s)"));
}

TEST_F(RecordReplayCli, ARunWithTelemetryReplaysAndStreamsItsReplay) {
  const Ran recorded = record("lab.log", "run", 5, {"--telemetry", "file:" + path("live.tlog")});
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  const Ran replayed = run({"replay", path("lab.log"), "--out", path("replay"), "--telemetry",
                            "file:" + path("replay.tlog")});
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  EXPECT_EQ(stateLines(replayed.out), stateLines(recorded.out));
  EXPECT_EQ(readText(path("replay/colormap.bin")), readText(path("run/colormap.bin")));
  EXPECT_GT(fs::file_size(path("replay.tlog")), 1000U);
  // Telemetry only watched the run: without it the replay is the same.
  const Ran quiet = run({"replay", path("lab.log"), "--out", path("quiet")});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(stateLines(quiet.out), stateLines(recorded.out));
  EXPECT_EQ(readText(path("quiet/colormap.bin")), readText(path("run/colormap.bin")));
}

TEST_F(RecordReplayCli, AResumedRunReplaysFromTheColoursItsStateDirectoryGaveIt) {
  ASSERT_EQ(record("first.log", "one", 8, {"--state-dir", path("state")}).exit_code, 0);
  const Ran resumed = record("lab.log", "two", 8, {"--state-dir", path("state")});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ASSERT_THAT(resumed.out, HasSubstr("state: resumed "));
  const Ran replayed = run({"replay", path("lab.log"), "--out", path("replay")});
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err << replayed.out;
  EXPECT_THAT(replayed.out, HasSubstr("resumed with "));
  EXPECT_EQ(stateLines(replayed.out), stateLines(resumed.out));
  EXPECT_EQ(readText(path("replay/colormap.bin")), readText(path("two/colormap.bin")));
}

TEST_F(RecordReplayCli, BadLogsAreOneLineErrorsWithTheByte) {
  std::ofstream(path("text.log")) << "not a log at all\n";
  Ran r = run({"replay", path("text.log")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "autochroma replay: " + path("text.log") +
                       ": byte 0: not a sensor log (magic \"not a lo\", expected \"ACSENLOG\")\n");
  r = run({"replay", path("missing.log")});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("missing.log: cannot open: No such file or directory"));
  r = run({"replay"});
  EXPECT_EQ(r.exit_code, 2);
  // --record refuses to append to what is not a log, and leaves it alone.
  r = record("text.log", "run", 1);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("--record: " + path("text.log") + ": byte 0: not a sensor log"));
  EXPECT_EQ(readText(path("text.log")), "not a log at all\n");
  r = run({"replay", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("usage: autochroma replay FILE"));
  r = run({"--help"});
  EXPECT_THAT(r.out + r.err, HasSubstr("replay"));
}

}  // namespace
}  // namespace autochroma
