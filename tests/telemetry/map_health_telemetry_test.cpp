// Issue 27's map health as telemetry, on reports built by hand: the MapHealth
// message keeps every figure and names the colours; the watch sends at once
// on a change of state and only then, warns once each time a colour enters
// Failed (with auto relearn off too) and when the light changes everywhere,
// and announces each relearning with what it queued.
#include "app/map_health_telemetry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace autochroma::app {
namespace {

using learning::ColorHealth;
using learning::ColorHealthState;
using learning::MapHealthReport;
using Relearning = color_learning::RobotContext::Relearning;

const std::vector<std::string> kNames{"pink", "yellow", "blue"};

ColorHealth health(ColorHealthState state, double share, double baseline) {
  ColorHealth h;
  h.state = state;
  h.share = share;
  h.baseline_share = baseline;
  return h;
}

MapHealthReport report(std::vector<ColorHealth> colors, bool global = false) {
  MapHealthReport r;
  r.colors = std::move(colors);
  r.global_change = global;
  return r;
}

TEST(MapHealthMessage, CarriesEveryFigureAndTheWorldsNames) {
  ColorHealth pink = health(ColorHealthState::kHealthy, 0.93, 0.95);
  pink.divergence = 0.12;
  pink.p_value = 0.4;
  pink.luminance_ratio = 0.97;
  pink.window_pixels = 1234;
  pink.bad_windows = 0;
  ColorHealth yellow = health(ColorHealthState::kFailed, 0.42, 0.91);
  yellow.bad_windows = 3;
  const ColorHealth fresh;  // unknown, no window yet: NaN shares
  const telemetry::MapHealth m =
      mapHealthMessage(report({pink, yellow, fresh}, true), kNames, false, 2);
  ASSERT_EQ(m.colors_size(), 3);
  EXPECT_EQ(m.colors(0).name(), "pink");
  EXPECT_EQ(m.colors(0).state(), telemetry::MapHealth::HEALTHY);
  EXPECT_FLOAT_EQ(m.colors(0).share(), 0.93f);
  EXPECT_FLOAT_EQ(m.colors(0).baseline_share(), 0.95f);
  EXPECT_FLOAT_EQ(m.colors(0).divergence(), 0.12f);
  EXPECT_FLOAT_EQ(m.colors(0).p_value(), 0.4f);
  EXPECT_FLOAT_EQ(m.colors(0).luminance_ratio(), 0.97f);
  EXPECT_EQ(m.colors(0).window_pixels(), 1234U);
  EXPECT_EQ(m.colors(1).state(), telemetry::MapHealth::FAILED);
  EXPECT_EQ(m.colors(1).bad_windows(), 3U);
  EXPECT_EQ(m.colors(2).state(), telemetry::MapHealth::UNKNOWN);
  EXPECT_TRUE(std::isnan(m.colors(2).share()));
  EXPECT_TRUE(m.global_change());
  EXPECT_FALSE(m.auto_relearn());
  EXPECT_EQ(m.relearn_count(), 2U);
  // A report with more colours than names still names each.
  const telemetry::MapHealth more =
      mapHealthMessage(report({pink, pink, pink, pink}), kNames, true, 0);
  EXPECT_EQ(more.colors(3).name(), "colour 3");
}

TEST(MapHealthWatch, SendsAtOnceOnAStateChangeAndOnlyThen) {
  MapHealthWatch watch;
  watch.reset(0);
  const Relearning none;
  // While learning the report is empty: nothing to send, whatever changes.
  EXPECT_FALSE(watch.update(report({}), true, 0, none, kNames).send_now);
  const auto healthy = report(
      {health(ColorHealthState::kHealthy, 0.9, 0.9), health(ColorHealthState::kUnknown, NAN, NAN)});
  EXPECT_TRUE(watch.update(healthy, true, 0, none, kNames).send_now) << "first colours";
  EXPECT_FALSE(watch.update(healthy, true, 0, none, kNames).send_now) << "no change: its rate";
  const auto suspect = report({health(ColorHealthState::kSuspect, 0.85, 0.9),
                               health(ColorHealthState::kUnknown, NAN, NAN)});
  const MapHealthWatch::Step s = watch.update(suspect, true, 0, none, kNames);
  EXPECT_TRUE(s.send_now);
  EXPECT_TRUE(s.warnings.empty()) << "suspect is not an alarm";
  EXPECT_TRUE(watch.update(suspect, false, 0, none, kNames).send_now) << "AUTO_RELEARN changed";
  EXPECT_FALSE(watch.update(suspect, false, 0, none, kNames).send_now);
  EXPECT_TRUE(watch.update(report(suspect.colors, true), false, 0, none, kNames).send_now)
      << "global change";
}

TEST(MapHealthWatch, WarnsEachTimeAColourEntersFailedEvenWithAutoRelearnOff) {
  MapHealthWatch watch;
  watch.reset(0);
  const Relearning none;
  const auto ok = report({health(ColorHealthState::kHealthy, 0.93, 0.95),
                          health(ColorHealthState::kHealthy, 0.9, 0.91)});
  EXPECT_TRUE(watch.update(ok, false, 0, none, kNames).warnings.empty());
  const auto failed = report({health(ColorHealthState::kHealthy, 0.93, 0.95),
                              health(ColorHealthState::kFailed, 0.42, 0.91)});
  const MapHealthWatch::Step s = watch.update(failed, false, 0, none, kNames);
  ASSERT_EQ(s.warnings.size(), 1U);
  EXPECT_EQ(s.warnings[0], "map health: yellow failing (share 0.42, baseline 0.91)");
  EXPECT_FALSE(s.relearning);
  EXPECT_TRUE(watch.update(failed, false, 0, none, kNames).warnings.empty()) << "once, not again";
  // Relearnt, it starts over unknown; failing again is warned again.
  EXPECT_TRUE(
      watch.update(report({ok.colors[0], ColorHealth{}}), false, 0, none, kNames).warnings.empty());
  EXPECT_EQ(watch.update(failed, false, 0, none, kNames).warnings.size(), 1U);
}

TEST(MapHealthWatch, AGlobalChangeIsWarnedWithHowManyFail) {
  MapHealthWatch watch;
  watch.reset(0);
  const Relearning none;
  const auto all = report(
      {health(ColorHealthState::kFailed, 0.3, 0.9), health(ColorHealthState::kFailed, 0.2, 0.9),
       health(ColorHealthState::kHealthy, 0.9, 0.9)},
      true);
  const MapHealthWatch::Step s = watch.update(all, true, 0, none, kNames);
  ASSERT_EQ(s.warnings.size(), 3U);
  EXPECT_EQ(s.warnings[0], "map health: pink failing (share 0.30, baseline 0.90)");
  EXPECT_EQ(s.warnings[2], "map health: the light changed everywhere (2 colours failing)");
}

TEST(MapHealthWatch, AnnouncesEachRelearningWithWhatItQueued) {
  MapHealthWatch watch;
  watch.reset(0);
  const auto r = report({health(ColorHealthState::kUnknown, NAN, NAN)});
  Relearning some;
  some.colors = {0, 1};
  MapHealthWatch::Step s = watch.update(r, true, 1, some, kNames);
  ASSERT_TRUE(s.relearning);
  EXPECT_EQ(*s.relearning, "light changed: relearning pink, yellow");
  EXPECT_TRUE(s.send_now) << "the count changed";
  EXPECT_FALSE(watch.update(r, true, 1, some, kNames).relearning) << "announced once";

  Relearning global;
  global.global = true;
  global.colors = {0, 1, 2};
  s = watch.update(r, true, 2, global, kNames);
  ASSERT_TRUE(s.relearning);
  EXPECT_EQ(*s.relearning, "light changed everywhere: relearning all 3 colours");

  Relearning asked = some;
  asked.by_operator = true;
  s = watch.update(report({}), true, 3, asked, kNames);
  ASSERT_TRUE(s.relearning) << "announced even while the report is empty";
  EXPECT_EQ(*s.relearning, "operator asked: relearning pink, yellow");
  EXPECT_FALSE(s.send_now) << "no MapHealth without colours";
}

}  // namespace
}  // namespace autochroma::app
