#include "app/sim/illumination_shard.hpp"

#include <algorithm>

#include "app/sim/experiment_record.hpp"
#include "app/sim/experiment_row_plan.hpp"

namespace autochroma::app {
namespace {

// worlds/*.textproto with a lighting schedule, and the worlds whose constant
// light the false alarms are counted under.
const std::vector<std::string> kChanging = {"lab-lamp-off", "lab-dusk", "lab-warm",
                                            "lab-dim-slight", "corridor1-lamp-off"};
const std::vector<std::string> kConstant = {"lab", "corridor1", "corridor2"};

bool among(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

base::Expected<IlluminationPlan> illuminationPlan(const ExperimentSetup& setup, bool digests) {
  IlluminationPlan plan;
  for (const std::string& w : setup.only_worlds) {
    if (!among(kChanging, w) && !among(kConstant, w))
      return base::Error{"--only-worlds: '" + w + "' is none of the schedules or constant worlds"};
  }
  if (!setup.variants.empty() || !setup.models.empty())
    return base::Error{"--variants and --models do not apply (GaussHist learns)"};
  const bool filtered = !setup.only_worlds.empty();
  for (const std::string& w : kChanging)
    if (!filtered || among(setup.only_worlds, w)) plan.schedules.push_back(w);
  for (const std::string& w : kConstant)
    if (!filtered || among(setup.only_worlds, w)) plan.constants.push_back(w);
  plan.trials = setup.trials;
  plan.job.max_learning_s = setup.max_sim_time_s;
  if (setup.watch_s > 0) plan.job.watch_s = setup.watch_s;
  if (setup.constant_watch_s > 0) plan.job.constant_watch_s = setup.constant_watch_s;
  if (digests) {
    for (const auto* names : {&plan.schedules, &plan.constants})
      for (const std::string& w : *names)
        plan.world_digests.push_back(worldDigest(setup.worlds + "/" + w + ".textproto"));
  }
  return plan;
}

std::vector<IlluminationJob> illuminationJobs(const IlluminationPlan& plan,
                                              const std::string& worlds_dir) {
  std::vector<IlluminationJob> jobs;
  for (const bool changing : {true, false}) {
    for (const std::string& w : changing ? plan.schedules : plan.constants) {
      for (int s = 1; s <= plan.trials; ++s) {
        IlluminationJob j = plan.job;
        j.world_path = worlds_dir + "/" + w + ".textproto";
        j.label = w;
        j.seed = static_cast<uint64_t>(s);
        j.changing = changing;
        jobs.push_back(j);
      }
    }
  }
  return jobs;
}

std::vector<std::pair<std::string, std::string>> illuminationSettings(
    const IlluminationPlan& plan) {
  std::vector<std::pair<std::string, std::string>> s{
      {"trials", std::to_string(plan.trials)},
      {"schedules", joinCommas(plan.schedules)},
      {"constants", joinCommas(plan.constants)},
      {"max-learning-s", exactNumber(plan.job.max_learning_s)},
      {"change-after-s", exactNumber(plan.job.change_after_s)},
      {"watch-s", exactNumber(plan.job.watch_s)},
      {"constant-watch-s", exactNumber(plan.job.constant_watch_s)},
      {"sample-period-s", exactNumber(plan.job.sample_period_s)}};
  std::vector<std::string> worlds = plan.schedules;
  worlds.insert(worlds.end(), plan.constants.begin(), plan.constants.end());
  for (size_t i = 0; i < plan.world_digests.size() && i < worlds.size(); ++i)
    s.emplace_back("world:" + worlds[i], plan.world_digests[i]);
  return s;
}

base::Expected<IlluminationPlan> illuminationPlanFromSettings(
    const std::vector<ShardSetting>& settings) {
  IlluminationPlan plan;
  SettingsReader reader(settings);
  const auto take = [&reader](const std::string& key) { return reader.take(key); };
  const auto fail = [&reader](const std::string& message) { return reader.fail(message); };
  const auto trials = reader.trials();
  if (!trials) return base::Error{trials.error()};
  plan.trials = trials.value();
  const auto schedules = take("schedules");
  if (!schedules) return base::Error{schedules.error()};
  plan.schedules = splitCommas(schedules.value());
  for (const std::string& w : plan.schedules)
    if (!among(kChanging, w)) return fail("schedules: '" + w + "' is no schedule");
  const auto constants = take("constants");
  if (!constants) return base::Error{constants.error()};
  plan.constants = splitCommas(constants.value());
  for (const std::string& w : plan.constants)
    if (!among(kConstant, w)) return fail("constants: '" + w + "' is no constant-light world");
  for (auto [key, to] : {std::pair{"max-learning-s", &plan.job.max_learning_s},
                         std::pair{"change-after-s", &plan.job.change_after_s},
                         std::pair{"watch-s", &plan.job.watch_s},
                         std::pair{"constant-watch-s", &plan.job.constant_watch_s},
                         std::pair{"sample-period-s", &plan.job.sample_period_s}}) {
    const auto text = take(key);
    if (!text) return base::Error{text.error()};
    const auto v = parseExactNumber(text.value());
    if (!v) return fail(std::string(key) + ": " + v.error());
    *to = v.value();
  }
  std::vector<std::string> worlds = plan.schedules;
  worlds.insert(worlds.end(), plan.constants.begin(), plan.constants.end());
  auto digests = reader.worldDigests(worlds);
  if (!digests) return base::Error{digests.error()};
  plan.world_digests = std::move(digests).value();
  return plan;
}

std::string illuminationRecord(const IlluminationTrial& t) {
  RecordWriter w;
  w.text("world", t.job.label)
      .integer("seed", static_cast<long long>(t.job.seed))
      .flag("changing", t.job.changing)
      .flag("ok", t.ok)
      .text("error", t.error)
      .integer("colors", static_cast<long long>(t.colors.size()));
  for (const std::string& c : t.colors)
    w.text("color", c);
  w.number("learning_done_s", t.learning_done_s)
      .number("change_s", t.change_s)
      .number("change_end_s", t.change_end_s)
      .number("end_s", t.end_s);
  std::vector<double> at, current, frozen;
  for (const AccuracySample& a : t.accuracy) {
    at.push_back(a.t_s);
    current.push_back(a.current);
    frozen.push_back(a.frozen);
  }
  w.numbers("accuracy_t_s", at)
      .numbers("accuracy_current", current)
      .numbers("accuracy_frozen", frozen);
  w.number("gt_before", t.gt_before)
      .number("gt_after", t.gt_after)
      .numbers("recall_before", t.recall_before)
      .numbers("recall_after", t.recall_after);
  std::vector<double> failure_t;
  std::vector<int> failure_color;
  for (const HealthFailure& f : t.failures) {
    failure_t.push_back(f.t_s);
    failure_color.push_back(f.color);
  }
  w.numbers("failure_t_s", failure_t)
      .integers("failure_color", failure_color)
      .numbers("global_changes", t.global_changes)
      .integer("relearnings", static_cast<long long>(t.relearnings.size()));
  for (const RelearnRecord& r : t.relearnings)
    w.number("relearn_t_s", r.t_s)
        .integers("relearn_colors", r.colors)
        .flag("relearn_global", r.global)
        .flag("relearn_retry", r.retry);
  std::vector<double> pose_t, pose_error;
  for (const PoseErrorSample& p : t.pose_error) {
    pose_t.push_back(p.t_s);
    pose_error.push_back(p.error_m);
  }
  w.numbers("pose_t_s", pose_t).numbers("pose_error_m", pose_error).number("wall_s", t.wall_s);
  return w.line();
}

base::Expected<IlluminationTrial> parseIlluminationRecord(const std::string& fields) {
  RecordReader r(fields);
  IlluminationTrial t;
  AUTOCHROMA_READ(text("world"), t.job.label);
  long long seed = 0, count = 0;
  AUTOCHROMA_READ(integer("seed"), seed);
  if (seed < 0) return base::Error{"field 'seed': negative"};
  t.job.seed = static_cast<uint64_t>(seed);
  AUTOCHROMA_READ(flag("changing"), t.job.changing);
  AUTOCHROMA_READ(flag("ok"), t.ok);
  AUTOCHROMA_READ(text("error"), t.error);
  AUTOCHROMA_READ(integer("colors"), count);
  if (count < 0 || count > 1000) return base::Error{"field 'colors': out of range"};
  for (long long i = 0; i < count; ++i) {
    std::string c;
    AUTOCHROMA_READ(text("color"), c);
    t.colors.push_back(c);
  }
  AUTOCHROMA_READ(number("learning_done_s"), t.learning_done_s);
  AUTOCHROMA_READ(number("change_s"), t.change_s);
  AUTOCHROMA_READ(number("change_end_s"), t.change_end_s);
  AUTOCHROMA_READ(number("end_s"), t.end_s);
  std::vector<double> at, current, frozen;
  AUTOCHROMA_READ(numbers("accuracy_t_s"), at);
  AUTOCHROMA_READ(numbers("accuracy_current"), current);
  AUTOCHROMA_READ(numbers("accuracy_frozen"), frozen);
  if (current.size() != at.size() || frozen.size() != at.size())
    return base::Error{"fields 'accuracy_*': lists of different lengths"};
  for (size_t i = 0; i < at.size(); ++i)
    t.accuracy.push_back({at[i], current[i], frozen[i]});
  AUTOCHROMA_READ(number("gt_before"), t.gt_before);
  AUTOCHROMA_READ(number("gt_after"), t.gt_after);
  AUTOCHROMA_READ(numbers("recall_before"), t.recall_before);
  AUTOCHROMA_READ(numbers("recall_after"), t.recall_after);
  std::vector<double> failure_t;
  std::vector<int> failure_color;
  AUTOCHROMA_READ(numbers("failure_t_s"), failure_t);
  AUTOCHROMA_READ(integers("failure_color"), failure_color);
  if (failure_t.size() != failure_color.size())
    return base::Error{"fields 'failure_*': lists of different lengths"};
  for (size_t i = 0; i < failure_t.size(); ++i)
    t.failures.push_back({failure_t[i], failure_color[i]});
  AUTOCHROMA_READ(numbers("global_changes"), t.global_changes);
  AUTOCHROMA_READ(integer("relearnings"), count);
  if (count < 0 || count > 100000) return base::Error{"field 'relearnings': out of range"};
  for (long long i = 0; i < count; ++i) {
    RelearnRecord rr;
    AUTOCHROMA_READ(number("relearn_t_s"), rr.t_s);
    AUTOCHROMA_READ(integers("relearn_colors"), rr.colors);
    AUTOCHROMA_READ(flag("relearn_global"), rr.global);
    AUTOCHROMA_READ(flag("relearn_retry"), rr.retry);
    t.relearnings.push_back(rr);
  }
  std::vector<double> pose_t, pose_error;
  AUTOCHROMA_READ(numbers("pose_t_s"), pose_t);
  AUTOCHROMA_READ(numbers("pose_error_m"), pose_error);
  if (pose_t.size() != pose_error.size())
    return base::Error{"fields 'pose_*': lists of different lengths"};
  for (size_t i = 0; i < pose_t.size(); ++i)
    t.pose_error.push_back({pose_t[i], pose_error[i]});
  AUTOCHROMA_READ(number("wall_s"), t.wall_s);
  if (auto s = r.finish(); !s) return base::Error{s.error()};
  return t;
}

std::string illuminationTimingsCsv(const std::vector<IlluminationTrial>& trials) {
  std::string csv = "kind,label,seed,wall_s\n";
  for (const IlluminationTrial& t : trials)
    csv += std::string(t.job.changing ? "changing," : "constant,") + t.job.label + "," +
           std::to_string(t.job.seed) + "," + exactNumber(t.wall_s) + "\n";
  return csv;
}

}  // namespace autochroma::app
