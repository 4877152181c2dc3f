// Sim runs streamed end to end: over a pty pair at 921600 baud-equivalent
// (read on the slave side, decoded with FrameParser and Reassembler), into a
// raw capture and a throttled .tlog, and with operator commands over an
// in-memory link. Waiting is poll() with a timeout; time is the run's clock.
#include <gtest/gtest.h>
#include <poll.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include "app/run_telemetry.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "base/atomic_file.hpp"
#include "link/status_text_chunks.hpp"
#include "link/tlog.hpp"
#include "linux/pty_link.hpp"
#include "support/small_world.hpp"
#include "telemetry_test_support.hpp"
#include "wire/commands.hpp"
#include "wire/mav_constants.hpp"
#include "wire/param_spec.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

using telemetry::testing::Station;

constexpr const char* kWorld = autochroma::testing::kSmallWorld;

world::World smallWorld() {
  auto w = planning::parseWorld(kWorld, "small");
  EXPECT_TRUE(w.ok()) << w.error();
  return w.value();
}

std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autochroma_tel_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

// The received run: transitions and the last model of each colour.
struct Received {
  std::vector<telemetry::Transition> transitions;
  std::map<std::string, models::ColorModel> models;
  int statuses = 0;
  int poses = 0;
  int thumbnails = 0;
  int digests = 0;
};

Received collect(const Station& station) {
  Received r;
  std::set<uint32_t> sequences;
  for (const telemetry::Envelope& e : station.envelopes) {
    // Priorities reorder envelopes, but none arrives twice.
    EXPECT_TRUE(sequences.insert(e.sequence()).second) << e.sequence();
    if (e.has_transition()) r.transitions.push_back(e.transition());
    if (e.has_color_model()) r.models[e.color_model().name()] = e.color_model();
    r.statuses += e.has_status() ? 1 : 0;
    r.poses += e.has_pose() ? 1 : 0;
    r.thumbnails += e.has_thumbnail() ? 1 : 0;
    r.digests += e.has_color_map_digest() ? 1 : 0;
  }
  return r;
}

void expectModelsMatch(const Received& got, const RunResult& run) {
  ASSERT_EQ(got.models.size(), run.colors.size());
  for (size_t c = 0; c < run.colors.size(); ++c) {
    const ColorOutcome& o = run.colors[c];
    ASSERT_TRUE(got.models.count(o.name)) << o.name;
    const models::ColorModel& m = got.models.at(o.name);
    EXPECT_EQ(m.valid(), o.valid) << o.name;
    EXPECT_EQ(m.samples(), o.samples) << o.name;
    EXPECT_EQ(m.p_value(), o.p_value) << o.name;
    EXPECT_EQ(m.attempts(), o.attempts) << o.name;
    const std::string kind = m.type() == models::GAUSSIAN    ? "gaussian"
                             : m.type() == models::HISTOGRAM ? "histogram"
                                                             : "none";
    if (o.valid) {
      EXPECT_EQ(kind, o.model) << o.name;
    }
    if (const auto* g = std::get_if<vision::GaussianModel>(&run.models[c])) {
      ASSERT_EQ(m.gaussian().mean_size(), 3);
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(m.gaussian().mean(k), g->mean()[static_cast<size_t>(k)]) << o.name;
    }
    if (const auto* h = std::get_if<vision::HistogramModel>(&run.models[c])) {
      EXPECT_EQ(m.histogram().total(), h->total()) << o.name;
      EXPECT_EQ(static_cast<size_t>(m.histogram().bin_index_size()), h->occupiedBins()) << o.name;
    }
  }
}

TEST(EndToEnd, ASimRunOverAPtyArrivesWhole) {
  auto master = hal::linux_links::PtyLink::openPair();
  ASSERT_TRUE(master.ok()) << master.error();
  const std::string slave_path = master.value()->slavePath();
  auto slave = hal::linux_links::PtyLink::openPath(slave_path, 921600);
  ASSERT_TRUE(slave.ok()) << slave.error();
  RunTelemetrySettings settings;
  settings.baud = 921600;
  settings.out_dir = tempDir("pty");
  auto telemetry = RunTelemetry::over(std::move(master).value(), settings);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();

  const world::World w = smallWorld();
  RunOptions options;
  options.seed = 1;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  std::vector<std::string> printed_paths;
  options.on_state_change = [&](const StateChange& s) { printed_paths.push_back(s.path); };
  RunResult run;
  std::atomic<bool> done{false};
  std::thread runner([&] {
    run = runLearningInSim(w, options).value();
    done = true;
  });
  Station station;
  std::array<uint8_t, 4096> buf;
  int idle_polls_after_done = 0;
  while (idle_polls_after_done < 3) {
    pollfd p{slave.value()->fd(), POLLIN, 0};
    if (::poll(&p, 1, 200) > 0 && (p.revents & POLLIN)) {
      while (const size_t n = slave.value()->read(buf))
        station.feed(std::span<const uint8_t>(buf.data(), n));
    } else if (done) {
      ++idle_polls_after_done;
    }
  }
  runner.join();

  const link::ParserStats& ps = station.parser().stats();
  EXPECT_EQ(ps.crc_errors, 0U);
  EXPECT_EQ(ps.frames_lost, 0U);
  EXPECT_EQ(ps.sequence_gaps, 0U);
  EXPECT_EQ(ps.bytes_discarded, 0U);
  EXPECT_EQ(station.parser().pendingBytes(), 0U);
  EXPECT_EQ(station.bad_envelopes, 0);
  const link::ReassemblyStats& rs = station.reassembler().stats();
  EXPECT_EQ(rs.dropped_timeout + rs.dropped_overflow + rs.malformed_chunks, 0U);

  const telemetry::TelemetryStats ts = telemetry.value()->telemetry().stats();
  EXPECT_EQ(ts.scheduler.dropped(), 0U);
  EXPECT_EQ(ts.scheduler.frames_sent, station.frames.size());
  EXPECT_EQ(station.envelopes.size(),
            ts.envelopes - ts.scheduler.of(telemetry::TrafficKind::kStatus).superseded -
                ts.scheduler.of(telemetry::TrafficKind::kPose).superseded -
                ts.scheduler.of(telemetry::TrafficKind::kColorModel).superseded -
                ts.scheduler.of(telemetry::TrafficKind::kColorMapDigest).superseded -
                ts.scheduler.of(telemetry::TrafficKind::kDetections).superseded -
                ts.scheduler.of(telemetry::TrafficKind::kThumbnail).superseded);

  const Received got = collect(station);
  // Every transition the run made, in order: the printer's leaf changes are
  // the subset with from != to.
  EXPECT_EQ(got.transitions.size(), ts.scheduler.of(telemetry::TrafficKind::kTransition).queued);
  std::vector<std::string> leaf_paths;
  for (const telemetry::Transition& t : got.transitions)
    if (t.from_state() != t.to_state()) leaf_paths.push_back(t.to_path());
  EXPECT_EQ(leaf_paths, printed_paths);
  EXPECT_GT(got.transitions.size(), 10U);
  // At their rates over the run (it may finish before max_sim_time_s).
  EXPECT_GE(got.statuses, static_cast<int>(2 * run.sim_time_s) - 1);
  EXPECT_GE(got.poses, static_cast<int>(5 * run.sim_time_s) - 1);
  EXPECT_GT(got.thumbnails, static_cast<int>(run.sim_time_s / 2));
  EXPECT_GT(got.digests, 0);
  expectModelsMatch(got, run);
  const size_t heartbeats = station.messages<link::Heartbeat>().size();
  EXPECT_GE(heartbeats, static_cast<size_t>(run.sim_time_s));
}

TEST(EndToEnd, ARawCaptureDecodesCompletely) {
  const std::string dir = tempDir("raw");
  const std::string path = dir + "/run.bin";
  auto telemetry = RunTelemetry::open("file:" + path, "", "", dir);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  RunOptions options;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  const RunResult run = runLearningInSim(smallWorld(), options).value();
  const auto bytes = base::readFile(path);
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  ASSERT_GT(bytes.value().size(), 10000U);
  Station station;
  station.feed({reinterpret_cast<const uint8_t*>(bytes.value().data()), bytes.value().size()});
  const link::ParserStats& ps = station.parser().stats();
  EXPECT_EQ(ps.crc_errors, 0U);
  EXPECT_EQ(ps.bytes_discarded, 0U);
  EXPECT_EQ(ps.bytes_in_frames, bytes.value().size());
  EXPECT_EQ(ps.frames_lost, 0U);
  EXPECT_EQ(station.bad_envelopes, 0);
  EXPECT_EQ(station.reassembler().inFlight(), 0U);
  expectModelsMatch(collect(station), run);
}

// A joint fault reaches the operator with its reason, as a STATUSTEXT (in
// chunks when long) that joins whole.
TEST(EndToEnd, AJointFaultIsReportedWithItsReason) {
  const std::string dir = tempDir("fault");
  const std::string path = dir + "/run.bin";
  auto telemetry = RunTelemetry::open("file:" + path, "", "", dir);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  RunOptions options;
  options.max_sim_time_s = 12;
  options.hook = telemetry.value().get();
  const auto run = runLearningInSim(smallWorld(), options, [](const SimFrame& f) {
    // The simulator's side injects it: the robot is the test's to break.
    auto& legs = const_cast<sim::LeggedRobotHal&>(f.robot).robot();
    legs.setStatus(f.frame.sim_time_s >= 5.0 && f.frame.sim_time_s < 6.0 ? hal::JointStatus::kFault
                                                                         : hal::JointStatus::kOk);
  });
  ASSERT_TRUE(run) << run.error();
  ASSERT_EQ(run.value().joint_faults.size(), 1U);
  EXPECT_EQ(run.value().joint_faults[0].reason, "sim: joints set to fault (injected)");
  const auto bytes = base::readFile(path);
  ASSERT_TRUE(bytes.ok()) << bytes.error();
  Station station;
  station.feed({reinterpret_cast<const uint8_t*>(bytes.value().data()), bytes.value().size()});
  link::StatusTextAssembler texts;
  std::vector<std::string> errors;
  for (const link::FrameBytes& f : station.frames) {
    const link::FrameView v = f.view();
    if (v.msgid() != link::StatusText::kId) continue;
    if (auto t = texts.add(link::decodeMessage<link::StatusText>(v).value(), 0);
        t && t->severity == wire::mav::kSeverityError)
      errors.push_back(t->text);
  }
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0], "joints fault: sim: joints set to fault (injected)");
}

TEST(EndToEnd, AThrottledTlogCaptureHasOneWholeFramePerRecord) {
  const std::string dir = tempDir("tlog");
  const std::string path = dir + "/run.tlog";
  auto telemetry = RunTelemetry::open("file:" + path, "57600", "", dir);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  RunOptions options;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  const RunResult run = runLearningInSim(smallWorld(), options).value();
  const auto log = link::readTlogFile(path);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log.value().skipped_records, 0U);
  EXPECT_EQ(log.value().parser.crc_errors, 0U);
  Station station;
  for (const link::TlogRecord& r : log.value().records)
    station.feed(r.frame.bytes());
  EXPECT_EQ(station.parser().stats().frames_lost, 0U);
  const auto s = telemetry.value()->telemetry().stats().scheduler;
  EXPECT_GT(s.mean_utilisation, 0.0);
  EXPECT_LE(s.mean_utilisation, 1.0);
  expectModelsMatch(collect(station), run);
}

TEST(EndToEnd, CommandsFromTheLinkActOnTheMachine) {
  telemetry::testing::LoopbackPair pair;
  struct Borrowed final : hal::ByteLink {
    explicit Borrowed(hal::ByteLink& l) : inner(l) {}
    size_t write(std::span<const uint8_t> b) override { return inner.write(b); }
    size_t read(std::span<uint8_t> b) override { return inner.read(b); }
    bool isOpen() const override { return true; }
    hal::ByteLink& inner;
  };
  RunTelemetrySettings settings;
  settings.out_dir = tempDir("cmd");
  auto telemetry = RunTelemetry::over(std::make_unique<Borrowed>(pair.robot()), settings);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  Station station;
  auto command = [](uint16_t id, float p1 = 0) {
    link::CommandLong c;
    c.target_system = 1;
    c.target_component = 1;
    c.command = id;
    c.param[0] = p1;
    return c;
  };
  RunOptions options;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  int frame = 0;
  int relearnt = -1;
  options.on_frame = [&](const FrameTrace& f) {
    station.drain(pair.station());
    ++frame;
    if (frame == 30) station.send(pair.station(), command(wire::kCmdStart));
    if (frame == 60) station.send(pair.station(), command(wire::kCmdPauseResume, 0));
    if (frame == 90) station.send(pair.station(), command(wire::kCmdPauseResume, 1));
    if (frame == 100) {
      // A colour other than the one being learnt, which can be relearnt.
      relearnt = (std::max(f.context.currentColor(), 0) + 1) % 3;
      station.send(pair.station(), command(wire::kCmdRelearnColor, relearnt));
    }
    if (frame == 101) {
      EXPECT_FALSE(f.context.learnt(relearnt)) << "forgotten, queued again";
    }
    if (frame == 110) station.send(pair.station(), command(wire::kCmdSaveMap));
    if (frame == 120) station.send(pair.station(), command(wire::kCmdAbort));
  };
  const RunResult run = runLearningInSim(smallWorld(), options).value();
  station.drain(pair.station());
  EXPECT_FALSE(run.finished);
  const auto acks = station.messages<link::CommandAck>();
  ASSERT_EQ(acks.size(), 6U);
  using wire::CommandResult;
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(CommandResult::kDenied));  // already running
  EXPECT_EQ(acks[1].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_EQ(acks[2].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_EQ(acks[3].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_EQ(acks[4].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_EQ(acks[5].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_TRUE(std::filesystem::exists(settings.out_dir + "/colormap.bin"));
  std::vector<std::string> entered;
  for (const telemetry::Envelope& e : station.envelopes)
    if (e.has_transition()) entered.push_back(e.transition().to_name());
  EXPECT_NE(std::find(entered.begin(), entered.end(), "Paused"), entered.end());
  ASSERT_FALSE(entered.empty());
  EXPECT_EQ(entered.back(), "Aborted");
  // The heartbeat follows the state: Aborted at the end.
  const auto hbs = station.messages<link::Heartbeat>();
  ASSERT_FALSE(hbs.empty());
  EXPECT_EQ(hbs.back().custom_mode, static_cast<uint32_t>(color_learning::kAborted));
  EXPECT_EQ(hbs.back().type, wire::mav::kTypeGroundRover);
}

// Issue 27's operator controls on a real run: AUTO_RELEARN set over the link
// reaches the running context at once, and relearn with param1 -1 queues
// what the light broke (while learning, with no map health yet: every colour
// learnt) and is announced as the operator's relearning.
TEST(EndToEnd, AutoRelearnIsLiveAndRelearnChangedQueuesTheLearntColours) {
  telemetry::testing::LoopbackPair pair;
  struct Borrowed final : hal::ByteLink {
    explicit Borrowed(hal::ByteLink& l) : inner(l) {}
    size_t write(std::span<const uint8_t> b) override { return inner.write(b); }
    size_t read(std::span<uint8_t> b) override { return inner.read(b); }
    bool isOpen() const override { return true; }
    hal::ByteLink& inner;
  };
  RunTelemetrySettings settings;
  auto telemetry = RunTelemetry::over(std::make_unique<Borrowed>(pair.robot()), settings);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  Station station;
  link::CommandLong relearn_changed;
  relearn_changed.target_system = 1;
  relearn_changed.target_component = 1;
  relearn_changed.command = wire::kCmdRelearnColor;
  relearn_changed.param[0] = -1.0f;
  RunOptions options;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  int frame = 0;
  int sent_at = -1;
  bool auto_relearn_at_start = false;
  bool auto_relearn_after_set = true;
  int relearnings = 0;
  std::vector<int> queued;
  options.on_frame = [&](const FrameTrace& f) {
    station.drain(pair.station());
    ++frame;
    if (frame == 2) {
      auto_relearn_at_start = f.context.autoRelearn();
      station.send(
          pair.station(),
          link::ParamSet{1, 1, "AUTO_RELEARN", wire::encodeParamValue(wire::ParamType::kInt32, 0),
                         wire::mav::kParamTypeInt32});
    }
    if (frame == 3) auto_relearn_after_set = f.context.autoRelearn();  // the set came in between
    bool some_learnt = false;
    for (int c = 0; c < 3; ++c)
      some_learnt |= f.context.learnt(c) && c != f.context.currentColor();
    if (sent_at < 0 && some_learnt) {
      sent_at = frame;
      station.send(pair.station(), relearn_changed);
    }
    if (sent_at > 0 && frame == sent_at + 2) {
      relearnings = f.context.relearnCount();
      queued = f.context.lastRelearning().colors;
    }
    if (sent_at > 0 && frame == sent_at + 3)
      station.send(
          pair.station(),
          link::CommandLong{.target_system = 1, .target_component = 1, .command = wire::kCmdAbort});
  };
  const RunResult run = runLearningInSim(smallWorld(), options).value();
  station.drain(pair.station());
  EXPECT_TRUE(auto_relearn_at_start) << "the parameter's default";
  EXPECT_FALSE(auto_relearn_after_set) << "live, not at the next run";
  ASSERT_GT(sent_at, 0) << "no colour was learnt in the run";
  EXPECT_EQ(relearnings, 1);
  EXPECT_FALSE(queued.empty());
  const auto acks = station.messages<link::CommandAck>();
  ASSERT_GE(acks.size(), 1U);
  EXPECT_EQ(acks[0].command, wire::kCmdRelearnColor);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(wire::CommandResult::kAccepted));
  bool announced = false;
  for (const link::StatusText& t : station.messages<link::StatusText>()) {
    if (t.text.rfind("operator asked: relearning", 0) == 0) {
      announced = true;
      EXPECT_EQ(t.severity, wire::mav::kSeverityWarning);
    }
  }
  EXPECT_TRUE(announced);
  bool evented = false;
  for (const telemetry::Envelope& e : station.envelopes) {
    if (!e.has_event_log()) continue;
    for (const auto& entry : e.event_log().entries())
      evented |= entry.text().rfind("operator asked: relearning", 0) == 0;
  }
  EXPECT_TRUE(evented);
  EXPECT_FALSE(run.finished);
}

}  // namespace
}  // namespace autochroma::app
