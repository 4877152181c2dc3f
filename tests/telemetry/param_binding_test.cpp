// The wire's parameter specs and the firmware's bindings agree: every spec is
// bound to a field, every binding has a spec, and each spec's default is the
// default of the field it binds (so the ground station, which knows only the
// specs, shows what a fresh robot runs with).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/robot_params.hpp"
#include "telemetry/param_table.hpp"
#include "wire/robot_param_specs.hpp"

namespace autochroma::telemetry {
namespace {

using wire::ParamSpec;
using wire::ParamType;

TEST(ParamBinding, EveryRobotSpecHasExactlyOneBindingAndEveryBindingASpec) {
  app::RobotTunables t;
  std::set<std::string> specs, bound;
  for (const ParamSpec& s : wire::robotParamSpecs()) {
    EXPECT_TRUE(wire::validateParamSpec(s).ok()) << s.name;
    EXPECT_TRUE(specs.insert(s.name).second) << s.name << " specified twice";
  }
  for (const NamedBinding& b : app::robotParamBindings(t))
    EXPECT_TRUE(bound.insert(b.name).second) << b.name << " bound twice";
  EXPECT_EQ(specs, bound);
  auto table = bindParamTable(wire::robotParamSpecs(), app::robotParamBindings(t));
  ASSERT_TRUE(table.ok()) << table.error();
  ASSERT_EQ(table.value().size(), wire::robotParamSpecs().size());
  for (size_t i = 0; i < table.value().size(); ++i) {
    EXPECT_EQ(table.value().spec(i).name, wire::robotParamSpecs()[i].name);  // the wire's order
    EXPECT_DOUBLE_EQ(table.value().value(i), wire::robotParamSpecs()[i].default_value)
        << wire::robotParamSpecs()[i].name << ": the struct's default differs from the spec's";
  }
}

TEST(ParamBinding, RefusesASpecWithoutBindingABindingWithoutSpecAndTwoBindings) {
  double a = 0, b = 0;
  const std::vector<ParamSpec> specs = {{"A", "", ParamType::kReal32, 0, 1, 0, ""},
                                        {"B", "", ParamType::kReal32, 0, 1, 0, ""}};
  auto missing = bindParamTable(specs, {{"A", bindField(a)}});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("'B'"), std::string::npos) << missing.error();
  EXPECT_NE(missing.error().find("not bound"), std::string::npos) << missing.error();

  auto extra =
      bindParamTable(specs, {{"A", bindField(a)}, {"B", bindField(b)}, {"C", bindField(a)}});
  ASSERT_FALSE(extra.ok());
  EXPECT_NE(extra.error().find("'C'"), std::string::npos) << extra.error();
  EXPECT_NE(extra.error().find("no parameter"), std::string::npos) << extra.error();

  auto twice =
      bindParamTable(specs, {{"A", bindField(a)}, {"B", bindField(b)}, {"A", bindField(b)}});
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().find("twice"), std::string::npos) << twice.error();

  auto ok = bindParamTable(specs, {{"B", bindField(b)}, {"A", bindField(a)}});
  ASSERT_TRUE(ok.ok()) << ok.error();
  ASSERT_TRUE(ok.value().set("B", 0.5).ok());
  EXPECT_EQ(b, 0.5);
  EXPECT_EQ(ok.value().spec(0).name, "A");  // the specs' order, not the bindings'
}

TEST(ParamBinding, AutoRelearnSetsTheFieldReachesARunAndCallsItsLiveHook) {
  app::RobotTunables t;
  std::vector<bool> live;
  ParamTable table =
      app::robotParamTable(t, {.auto_relearn = [&live](bool on) { live.push_back(on); }});
  EXPECT_TRUE(t.learning.operating.auto_relearn) << "on by default";
  ASSERT_TRUE(table.set("AUTO_RELEARN", 0).ok());
  EXPECT_FALSE(t.learning.operating.auto_relearn);
  EXPECT_FALSE(table.set("AUTO_RELEARN", 2).ok()) << "0 or 1";
  EXPECT_FALSE(table.set("AUTO_RELEARN", 0.5).ok());
  EXPECT_EQ(live, (std::vector<bool>{false})) << "once, for the accepted set only";
  color_learning::ColorLearningParams run;
  planning::PlannerWeights weights;
  app::applyTunables(t, run, weights);
  EXPECT_FALSE(run.operating.auto_relearn);
  // Without hooks (the freespace run's table), a set changes the field only.
  app::RobotTunables plain;
  ParamTable no_hooks = app::robotParamTable(plain);
  ASSERT_TRUE(no_hooks.set("AUTO_RELEARN", 0).ok());
  EXPECT_FALSE(plain.learning.operating.auto_relearn);
}

TEST(ParamBinding, FreeSpaceParametersSetTheTrainerSettings) {
  app::RobotTunables t;
  ParamTable table = app::robotParamTable(t);
  ASSERT_TRUE(table.set("FS_HIST_BINS", 20).ok());
  ASSERT_TRUE(table.set("FS_GMM_COMP", 0).ok());  // 0: chosen by cross-validation
  ASSERT_TRUE(table.set("FS_THETA", 0.25).ok());
  freespace::TrainerSettings run;
  run.kind = freespace::ClassifierKind::kHistogram;  // not a parameter: must survive
  app::applyFreeSpaceTunables(t, run);
  EXPECT_EQ(run.bins, 20);
  EXPECT_EQ(run.components, 0);
  EXPECT_EQ(run.theta, 0.25);
  EXPECT_EQ(run.kind, freespace::ClassifierKind::kHistogram);
  // The command line's ranges: --bins 1..256, --components 0..16.
  EXPECT_FALSE(table.set("FS_HIST_BINS", 257).ok());
  EXPECT_FALSE(table.set("FS_GMM_COMP", 17).ok());
  EXPECT_FALSE(table.set("FS_THETA", 1.5).ok());
}

}  // namespace
}  // namespace autochroma::telemetry
