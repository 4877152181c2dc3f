// The MAVLink parameter protocol over an in-memory link: list, read by name
// and index, set with range checks, bytewise int32 values, and persistence.
#include "telemetry/param_protocol.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <filesystem>

#include "app/robot_params.hpp"
#include "base/atomic_file.hpp"
#include "telemetry/param_file.hpp"
#include "telemetry/streamer.hpp"
#include "telemetry_test_support.hpp"
#include "wire/mav_constants.hpp"
#include "wire/param_spec.hpp"

namespace autochroma::telemetry {
namespace {

using namespace wire;  // NOLINT(google-build-using-namespace): the value encoding
using app::robotParamTable;
using app::RobotTunables;

struct Fixture {
  testing::LoopbackPair pair;
  hal::ManualClock clock;
  RobotTunables tunables;
  ParamTable table = robotParamTable(tunables);
  Telemetry robot{pair.robot(), clock, {}};
  testing::Station station;

  explicit Fixture(const std::string& persist = "") { robot.setParams(&table, persist); }
  void exchange() {
    robot.poll();
    station.drain(pair.station());
  }
  std::vector<link::ParamValue> values() const { return station.messages<link::ParamValue>(); }
};

TEST(ParamProtocol, ListAnswersEveryParameterWithCountAndIndex) {
  Fixture f;
  f.station.send(f.pair.station(), link::ParamRequestList{1, 1});
  f.exchange();
  const auto values = f.values();
  ASSERT_EQ(values.size(), f.table.size());
  for (size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(values[i].param_index, i);
    EXPECT_EQ(values[i].param_count, f.table.size());
    EXPECT_EQ(values[i].param_id, f.table.spec(i).name);
  }
}

TEST(ParamProtocol, ReadsByNameAndIndexWithTheSpecsEncoding) {
  Fixture f;
  f.station.send(f.pair.station(), link::ParamRequestRead{1, 1, "CL_ANG_TH", -1});
  const size_t trials = *f.table.find("FIT_TRIALS");
  f.station.send(f.pair.station(), link::ParamRequestRead{1, 1, "", static_cast<int16_t>(trials)});
  f.station.send(f.pair.station(), link::ParamRequestRead{1, 1, "NOPE", -1});
  f.exchange();
  const auto values = f.values();
  ASSERT_EQ(values.size(), 2U);
  EXPECT_EQ(values[0].param_type, mav::kParamTypeReal32);
  EXPECT_FLOAT_EQ(values[0].param_value, 6.2831855f);
  EXPECT_EQ(values[1].param_id, "FIT_TRIALS");
  EXPECT_EQ(values[1].param_type, mav::kParamTypeInt32);
  // Bytewise: the float field holds the int32's bytes.
  EXPECT_EQ(std::bit_cast<int32_t>(values[1].param_value), 100);
  const auto texts = f.station.messages<link::StatusText>();
  ASSERT_EQ(texts.size(), 1U);
  EXPECT_NE(texts[0].text.find("NOPE"), std::string::npos);
}

TEST(ParamProtocol, SetChangesTheFieldPersistsAndEchoes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("autochroma_pp_" + std::to_string(::getpid()) + ".txt"))
                               .string();
  Fixture f(path);
  f.station.send(f.pair.station(),
                 link::ParamSet{1, 1, "FIT_TRIALS", encodeParamValue(ParamType::kInt32, 250),
                                mav::kParamTypeInt32});
  f.station.send(f.pair.station(),
                 link::ParamSet{1, 1, "CL_TIME_COLOR", 15.0f, mav::kParamTypeReal32});
  f.exchange();
  EXPECT_EQ(f.tunables.learning.learner.fit.num_trials, 250);
  EXPECT_EQ(f.tunables.learning.time_per_color_s, 15.0);
  const auto values = f.values();
  ASSERT_EQ(values.size(), 2U);
  EXPECT_EQ(std::bit_cast<int32_t>(values[0].param_value), 250);
  EXPECT_EQ(values[1].param_value, 15.0f);
  const auto text = base::readFile(path);
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text.value().find("FIT_TRIALS=250\n"), std::string::npos) << text.value();
  EXPECT_EQ(f.robot.stats().params.sets_accepted, 2U);
  std::filesystem::remove(path);
}

TEST(ParamProtocol, RefusedSetsAnswerTheOldValueAndSayWhy) {
  Fixture f;
  f.station.send(f.pair.station(),
                 link::ParamSet{1, 1, "CL_ANG_TH", 100.0f, mav::kParamTypeReal32});
  f.station.send(f.pair.station(),
                 link::ParamSet{1, 1, "FIT_TRIALS", 5.0f, mav::kParamTypeReal32});  // wrong type
  f.station.send(f.pair.station(), link::ParamSet{9, 1, "CL_ANG_TH", 1.0f, mav::kParamTypeReal32});
  f.exchange();
  EXPECT_EQ(f.tunables.learning.rotation_limit_rad, 6.283185307179586);
  EXPECT_EQ(f.tunables.learning.learner.fit.num_trials, 100);
  const auto values = f.values();
  ASSERT_EQ(values.size(), 2U);  // nothing for system 9
  EXPECT_FLOAT_EQ(values[0].param_value, 6.2831855f);
  EXPECT_EQ(std::bit_cast<int32_t>(values[1].param_value), 100);
  const auto texts = f.station.messages<link::StatusText>();
  ASSERT_EQ(texts.size(), 2U);
  EXPECT_NE(texts[0].text.find("outside"), std::string::npos) << texts[0].text;
  EXPECT_NE(texts[1].text.find("type"), std::string::npos) << texts[1].text;
  EXPECT_EQ(f.robot.stats().params.sets_rejected, 2U);
}

TEST(ParamProtocol, Int32ValuesAreBytewiseExact) {
  for (int32_t v : {0, 1, -1, 7, 1 << 24, (1 << 24) + 1, 2147483647}) {
    EXPECT_EQ(decodeParamValue(ParamType::kInt32, encodeParamValue(ParamType::kInt32, v)), v);
  }
}

}  // namespace
}  // namespace autochroma::telemetry
