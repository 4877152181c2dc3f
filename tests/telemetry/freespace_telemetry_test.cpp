// `freespace --telemetry`: the FS_* parameters are the trainer's settings. They
// start at the command line's values, a PARAM_SET is saved to params.txt at
// once, and the next run trains with it; transitions go out named from the
// free-space machine through the app's adapter.
#include "app/freespace_telemetry.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/sim/sim_freespace_run.hpp"
#include "free_space/free_space_machine.hpp"
#include "telemetry_test_support.hpp"
#include "wire/image_messages.hpp"
#include "wire/mav_constants.hpp"
#include "wire/param_spec.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

using telemetry::testing::LoopbackPair;
using telemetry::testing::Station;

// FreeSpaceTelemetry owns its link; the test keeps the pair.
class SharedEnd final : public hal::ByteLink {
 public:
  explicit SharedEnd(hal::ByteLink& inner) : inner_(inner) {}
  size_t write(std::span<const uint8_t> bytes) override { return inner_.write(bytes); }
  size_t read(std::span<uint8_t> buffer) override { return inner_.read(buffer); }
  bool isOpen() const override { return true; }

 private:
  hal::ByteLink& inner_;
};

std::string freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autochroma_fs_telemetry_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

freespace::TrainerSettings commandLine(int bins, int components, double theta) {
  freespace::TrainerSettings s;
  s.bins = bins;
  s.components = components;
  s.theta = theta;
  return s;
}

double valueOf(telemetry::ParamTable& table, const char* name) {
  return table.value(*table.find(name));
}

TEST(FreeSpaceTelemetry, ParametersStartAtTheCommandLineAndASetTrainsTheNextRun) {
  const std::string params = freshDir("set") + "/params.txt";
  {
    LoopbackPair pair;
    FreeSpaceTelemetry t(std::make_unique<SharedEnd>(pair.robot()), params);
    ASSERT_TRUE(t.loadParams().ok());  // no file yet
    freespace::TrainerSettings run = commandLine(20, 2, 0.3);
    t.configure(run);
    EXPECT_EQ(run.bins, 20);  // nothing overrides the command line
    EXPECT_EQ(run.components, 2);
    EXPECT_EQ(run.theta, 0.3);
    EXPECT_EQ(valueOf(t.params(), "FS_HIST_BINS"), 20);  // the table shows what is in force
    EXPECT_EQ(valueOf(t.params(), "FS_GMM_COMP"), 2);
    EXPECT_FLOAT_EQ(static_cast<float>(valueOf(t.params(), "FS_THETA")), 0.3f);

    hal::ManualClock clock;
    t.onStart(clock);
    Station station;
    station.send(pair.station(), link::ParamSet{1, 1, "FS_GMM_COMP",
                                                wire::encodeParamValue(wire::ParamType::kInt32, 4),
                                                wire::mav::kParamTypeInt32});
    t.onStep("Learning > Collecting", free_space::kCollecting);
    station.drain(pair.station());
    const auto values = station.messages<link::ParamValue>();
    ASSERT_EQ(values.size(), 1U);
    EXPECT_EQ(values[0].param_id, "FS_GMM_COMP");
    EXPECT_EQ(wire::decodeParamValue(wire::ParamType::kInt32, values[0].param_value), 4);
    ASSERT_TRUE(std::filesystem::exists(params)) << "a set is persisted at once";
  }
  // The next run: params.txt overrides its command line.
  LoopbackPair pair;
  FreeSpaceTelemetry next(std::make_unique<SharedEnd>(pair.robot()), params);
  ASSERT_TRUE(next.loadParams().ok());
  freespace::TrainerSettings run = commandLine(12, 1, 0.0);
  run.kind = freespace::ClassifierKind::kHistogram;  // not a parameter: kept
  next.configure(run);
  EXPECT_EQ(run.components, 4);
  EXPECT_EQ(run.bins, 20);
  EXPECT_FLOAT_EQ(static_cast<float>(run.theta), 0.3f);
  EXPECT_EQ(run.kind, freespace::ClassifierKind::kHistogram);
}

TEST(FreeSpaceTelemetry, AMalformedParameterFileIsRefusedNamingFileAndLine) {
  const std::string params = freshDir("bad") + "/params.txt";
  std::ofstream(params) << "FS_HIST_BINS=12\nFS_GMM_COMP=99\n";
  LoopbackPair pair;
  FreeSpaceTelemetry t(std::make_unique<SharedEnd>(pair.robot()), params);
  const auto loaded = t.loadParams();
  ASSERT_FALSE(loaded.ok());
  EXPECT_NE(loaded.error().find(params + ":2:"), std::string::npos) << loaded.error();
}

TEST(FreeSpaceTelemetry, TransitionsGoOutNamedFromTheFreeSpaceMachine) {
  LoopbackPair pair;
  FreeSpaceTelemetry t(std::make_unique<SharedEnd>(pair.robot()));
  EXPECT_EQ(t.observer(), nullptr);  // before the run starts
  hal::ManualClock clock;
  t.onStart(clock);
  ASSERT_NE(t.observer(), nullptr);
  t.observer()->onTransition(free_space::kIdle, free_space::kCollecting, free_space::kStart);
  t.onStep("Learning > Collecting", free_space::kCollecting);
  Station station;
  station.drain(pair.station());
  std::vector<telemetry::Transition> got;
  for (const telemetry::Envelope& e : station.envelopes)
    if (e.has_transition()) got.push_back(e.transition());
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].from_name(), "Idle");
  EXPECT_EQ(got[0].to_name(), "Collecting");
  EXPECT_EQ(got[0].event_name(), "Start");
  EXPECT_EQ(got[0].to_path(), "Learning > Collecting");
}

// The whole way: a run built with the hook trains with FS_GMM_COMP from
// params.txt rather than the command line's one component.
TEST(FreeSpaceTelemetry, ARunTrainsWithTheParameterFile) {
  const std::string dir = freshDir("run");
  std::ofstream(dir + "/params.txt") << "FS_GMM_COMP=2\n";
  auto world = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/maze-normal.textproto");
  ASSERT_TRUE(world.ok()) << world.error();
  LoopbackPair pair;
  FreeSpaceTelemetry t(std::make_unique<SharedEnd>(pair.robot()), dir + "/params.txt");
  ASSERT_TRUE(t.loadParams().ok());
  FreeSpaceRunOptions options;  // the command line's defaults: GMM, one component
  ASSERT_EQ(options.trainer.components, 1);
  options.hook = &t;
  auto run = runFreeSpace(world.value(), options);
  ASSERT_TRUE(run.ok()) << run.error();
  ASSERT_TRUE(run.value().classifier.trained()) << run.value().error;
  EXPECT_EQ(run.value().classifier.components(), 2);

  // The map the station gets is every test view fused in the odometry frame:
  // floor and walls both, and the robot on it.
  Station station;
  station.drain(pair.station());
  const telemetry::Envelope* map = nullptr;
  for (const telemetry::Envelope& e : station.envelopes)
    if (e.has_free_space_map()) map = &e;
  ASSERT_NE(map, nullptr);
  auto grid = wire::gridFromMessage(map->free_space_map());
  ASSERT_TRUE(grid.ok()) << grid.error();
  const wire::ProbabilityGrid& g = grid.value();
  EXPECT_EQ(g.frame, telemetry::FreeSpaceMap::ODOMETRY);
  EXPECT_EQ(g.views_fused, run.value().test.size());
  size_t free = 0, obstacle = 0;
  EXPECT_TRUE(g.free_probability.empty()) << "one minus P(obstacle), not sent";
  for (float p : g.occupancy_probability) {
    if (p < 0.4f) ++free;
    if (p > 0.6f) ++obstacle;
  }
  const size_t cells = g.occupancy_probability.size();
  EXPECT_GT(free, cells / 50);
  EXPECT_GT(obstacle, cells / 20);
  EXPECT_LT(map->ByteSizeLong(), 16000U) << "a map the link can carry";
  const hal::Pose2D& last = run.value().test.back().pose;
  EXPECT_NEAR(g.robot_x_m, last.x_m, 1e-4);
  EXPECT_NEAR(g.robot_y_m, last.y_m, 1e-4);
}

}  // namespace
}  // namespace autochroma::app
