#include "app/sim/experiment_row_record.hpp"

#include "app/sim/experiment_record.hpp"

namespace autochroma::app {
namespace {

void writeLoc(RecordWriter& w, const std::string& prefix, const LocalizationSummary& loc) {
  w.flag(prefix, loc.ran)
      .number(prefix + "_x_cm", loc.x_cm)
      .number(prefix + "_y_cm", loc.y_cm)
      .number(prefix + "_theta_deg", loc.theta_deg);
}

base::Status readLoc(RecordReader& r, const std::string& prefix, LocalizationSummary* loc) {
  const auto ran = r.flag(prefix);
  if (!ran) return base::Error{ran.error()};
  loc->ran = ran.value();
  for (auto [name, to] : {std::pair{"_x_cm", &loc->x_cm}, std::pair{"_y_cm", &loc->y_cm},
                          std::pair{"_theta_deg", &loc->theta_deg}}) {
    const auto v = r.number(prefix + name);
    if (!v) return base::Error{v.error()};
    *to = v.value();
  }
  return base::Ok{};
}

base::Expected<TestLight> parseTestLight(const std::string& name) {
  for (TestLight l : kAllTestLights)
    if (testLightName(l) == name) return l;
  return base::Error{"'" + name + "' is no test light"};
}

}  // namespace

std::string rowRecord(const ExperimentRow& row) {
  RecordWriter w;
  w.text("world", row.job.label)
      .text("model", learning::modelPolicyName(row.job.policy))
      .text("variant", row.job.variant)
      .integer("seed", static_cast<long long>(row.job.seed))
      .flag("ok", row.ok)
      .text("error", row.error)
      .flag("finished", row.finished)
      .flag("planning_success", row.planning_success)
      .number("accuracy", row.accuracy)
      .number("gt_accuracy", row.gt_accuracy)
      .integer("storage", static_cast<long long>(row.storage))
      .integer("colors_learnt", row.colors_learnt)
      .integer("colors_total", row.colors_total)
      .number("sim_time_s", row.sim_time_s)
      .number("wall_time_s", row.wall_time_s);
  writeLoc(w, "loc", row.loc);
  writeLoc(w, "gt_loc", row.baseline_loc);
  w.integer("lights", static_cast<long long>(row.lit.size()));
  for (const LitAccuracy& l : row.lit)
    w.text("light", testLightName(l.light))
        .number("light_accuracy", l.accuracy)
        .number("light_gt_accuracy", l.gt_accuracy);
  return w.line();
}

base::Expected<ExperimentRow> parseRowRecord(const std::string& fields) {
  RecordReader r(fields);
  ExperimentRow row;
  AUTOCHROMA_READ(text("world"), row.job.label);
  std::string model;
  AUTOCHROMA_READ(text("model"), model);
  const auto policy = learning::parseModelPolicy(model);
  if (!policy) return base::Error{"field 'model': " + policy.error()};
  row.job.policy = policy.value();
  AUTOCHROMA_READ(text("variant"), row.job.variant);
  long long seed = 0;
  AUTOCHROMA_READ(integer("seed"), seed);
  if (seed < 0) return base::Error{"field 'seed': negative"};
  row.job.seed = static_cast<uint64_t>(seed);
  AUTOCHROMA_READ(flag("ok"), row.ok);
  AUTOCHROMA_READ(text("error"), row.error);
  AUTOCHROMA_READ(flag("finished"), row.finished);
  AUTOCHROMA_READ(flag("planning_success"), row.planning_success);
  AUTOCHROMA_READ(number("accuracy"), row.accuracy);
  AUTOCHROMA_READ(number("gt_accuracy"), row.gt_accuracy);
  long long storage = 0, learnt = 0, total = 0;
  AUTOCHROMA_READ(integer("storage"), storage);
  AUTOCHROMA_READ(integer("colors_learnt"), learnt);
  AUTOCHROMA_READ(integer("colors_total"), total);
  if (storage < 0 || learnt < 0 || total < 0 || learnt > total || total > 1000000)
    return base::Error{"fields 'storage', 'colors_learnt', 'colors_total': out of range"};
  row.storage = static_cast<size_t>(storage);
  row.colors_learnt = static_cast<int>(learnt);
  row.colors_total = static_cast<int>(total);
  AUTOCHROMA_READ(number("sim_time_s"), row.sim_time_s);
  AUTOCHROMA_READ(number("wall_time_s"), row.wall_time_s);
  if (auto s = readLoc(r, "loc", &row.loc); !s) return base::Error{s.error()};
  if (auto s = readLoc(r, "gt_loc", &row.baseline_loc); !s) return base::Error{s.error()};
  long long lights = 0;
  AUTOCHROMA_READ(integer("lights"), lights);
  if (lights < 0 || lights > static_cast<long long>(kAllTestLights.size()))
    return base::Error{"field 'lights': " + std::to_string(lights) + " is not 0.." +
                       std::to_string(kAllTestLights.size())};
  for (long long i = 0; i < lights; ++i) {
    std::string name;
    AUTOCHROMA_READ(text("light"), name);
    const auto light = parseTestLight(name);
    if (!light) return base::Error{"field 'light': " + light.error()};
    LitAccuracy l{light.value(), 0.0, 0.0};
    AUTOCHROMA_READ(number("light_accuracy"), l.accuracy);
    AUTOCHROMA_READ(number("light_gt_accuracy"), l.gt_accuracy);
    row.lit.push_back(l);
    row.job.test_lights.push_back(l.light);
  }
  if (auto s = r.finish(); !s) return base::Error{s.error()};
  return row;
}

}  // namespace autochroma::app
