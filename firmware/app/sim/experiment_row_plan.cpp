#include "app/sim/experiment_row_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <span>

#include "app/sim/camera_ablation_tables.hpp"
#include "app/sim/experiment_filters.hpp"
#include "app/sim/experiment_record.hpp"
#include "app/sim/generalisation_tables.hpp"
#include "base/crc32.hpp"
#include "sim/camera_effects.hpp"
#include "world/configs.hpp"

namespace autochroma::app {
namespace {

const std::vector<std::string> kWorlds = {"lab", "corridor1", "corridor2"};
constexpr learning::ModelPolicy kPolicies[] = {learning::ModelPolicy::kAllGauss,
                                               learning::ModelPolicy::kAllHist,
                                               learning::ModelPolicy::kGaussHist};

std::vector<std::string> cameraVariantNames() {
  std::vector<std::string> names{kAllOffVariant};
  for (sim::CameraEffect e : sim::kAllCameraEffects)
    names.emplace_back(sim::cameraEffectName(e));
  names.emplace_back(kAllOnVariant);
  return names;
}

// The world a camera-ablation variant learns in, from the loaded one.
std::function<world::World(const world::World&)> variantWorld(const std::string& name) {
  if (name == kAllOffVariant) return sim::withNoCameraEffects;
  if (name == kAllOnVariant) return sim::withAllCameraEffects;
  for (sim::CameraEffect e : sim::kAllCameraEffects)
    if (sim::cameraEffectName(e) == name)
      return [e](const world::World& w) { return sim::withOnlyCameraEffect(w, e); };
  return {};
}

std::string worldPath(const RowPlan& plan, const std::string& worlds_dir,
                      const std::string& world) {
  return worlds_dir + (plan.experiment == "table2" ? "/configs/" : "/") + world + ".textproto";
}

std::vector<std::string> policyNames(const std::vector<learning::ModelPolicy>& policies) {
  std::vector<std::string> names;
  for (learning::ModelPolicy p : policies)
    names.emplace_back(learning::modelPolicyName(p));
  return names;
}

}  // namespace

std::string worldDigest(const std::string& path) {
  const auto world = planning::loadWorldOrConfig(path);
  if (!world) return "unloadable";
  const std::string bytes = world.value().SerializeAsString();
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x",
                static_cast<unsigned>(base::crc32(std::span<const uint8_t>(
                    reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()))));
  return std::string("crc32 ") + hex;
}

namespace {

base::Expected<std::vector<std::string>> configNames(const std::string& worlds_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(worlds_dir + "/configs", ec))
    if (e.path().extension() == ".textproto") names.push_back(e.path().stem().string());
  if (ec || names.empty()) return base::Error{worlds_dir + "/configs: no configurations found"};
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

bool isRowExperiment(const std::string& experiment) {
  return experiment == "table1" || experiment == "table2" || experiment == "camera-ablation" ||
         experiment == "generalisation";
}

base::Expected<RowPlan> rowPlan(const std::string& experiment, const ExperimentSetup& setup,
                                bool digests) {
  RowPlan plan;
  plan.experiment = experiment;
  plan.trials = setup.trials;
  plan.max_sim_time_s = setup.max_sim_time_s;
  const bool ablation = experiment == "camera-ablation";
  if (!ablation && !setup.variants.empty()) return base::Error{"--variants: camera-ablation only"};
  if ((ablation || experiment == "table2") && !setup.models.empty())
    return base::Error{"--models: GaussHist only"};
  if (experiment == "table2") {
    const auto configs = configNames(setup.worlds);
    if (!configs) return base::Error{configs.error()};
    const auto kept = keep(configs.value(), setup.only_worlds, "only-worlds");
    if (!kept) return base::Error{kept.error()};
    plan.worlds = kept.value();
  } else {
    const auto kept = keep(kWorlds, setup.only_worlds, "only-worlds");
    if (!kept) return base::Error{kept.error()};
    plan.worlds = kept.value();
  }
  if (ablation || experiment == "table2") {
    plan.policies = {learning::ModelPolicy::kGaussHist};
  } else {
    const std::vector<learning::ModelPolicy> all(std::begin(kPolicies), std::end(kPolicies));
    const auto kept = keep(policyNames(all), setup.models, "models");
    if (!kept) return base::Error{kept.error()};
    for (learning::ModelPolicy p : all)
      if (std::find(kept.value().begin(), kept.value().end(), learning::modelPolicyName(p)) !=
          kept.value().end())
        plan.policies.push_back(p);
  }
  if (ablation) {
    const auto kept = keep(cameraVariantNames(), setup.variants, "variants");
    if (!kept) return base::Error{kept.error()};
    plan.variants = kept.value();
  }
  if (experiment == "generalisation")
    plan.lights.assign(kAllTestLights.begin(), kAllTestLights.end());
  if (digests)
    for (const std::string& w : plan.worlds)
      plan.world_digests.push_back(worldDigest(worldPath(plan, setup.worlds, w)));
  return plan;
}

std::vector<ExperimentJob> rowJobs(const RowPlan& plan, const std::string& worlds_dir) {
  const std::vector<std::string> variants =
      plan.variants.empty() ? std::vector<std::string>{""} : plan.variants;
  std::vector<ExperimentJob> jobs;
  for (const std::string& w : plan.worlds) {
    for (learning::ModelPolicy p : plan.policies) {
      for (const std::string& v : variants) {
        for (int s = 1; s <= plan.trials; ++s) {
          ExperimentJob job;
          job.world_path = worldPath(plan, worlds_dir, w);
          job.label = w;
          job.policy = p;
          job.seed = static_cast<uint64_t>(s);
          job.localize = plan.experiment == "table2";
          job.variant = v;
          if (!v.empty()) job.adapt_world = variantWorld(v);
          job.test_lights = plan.lights;
          job.max_sim_time_s = plan.max_sim_time_s;
          jobs.push_back(std::move(job));
        }
      }
    }
  }
  return jobs;
}

std::vector<std::pair<std::string, std::string>> rowPlanSettings(const RowPlan& plan) {
  std::vector<std::string> lights;
  for (TestLight l : plan.lights)
    lights.emplace_back(testLightName(l));
  std::vector<std::pair<std::string, std::string>> settings{
      {"trials", std::to_string(plan.trials)}, {"max-time-s", exactNumber(plan.max_sim_time_s)},
      {"worlds", joinCommas(plan.worlds)},     {"models", joinCommas(policyNames(plan.policies))},
      {"variants", joinCommas(plan.variants)}, {"lights", joinCommas(lights)}};
  for (size_t i = 0; i < plan.world_digests.size() && i < plan.worlds.size(); ++i)
    settings.emplace_back("world:" + plan.worlds[i], plan.world_digests[i]);
  return settings;
}

base::Expected<RowPlan> rowPlanFromSettings(const std::string& experiment,
                                            const std::vector<ShardSetting>& settings) {
  RowPlan plan;
  plan.experiment = experiment;
  SettingsReader reader(settings);
  const auto take = [&reader](const std::string& key) { return reader.take(key); };
  const auto fail = [&reader](const std::string& message) { return reader.fail(message); };
  const auto trials = reader.trials();
  if (!trials) return base::Error{trials.error()};
  plan.trials = trials.value();
  const auto max_time = take("max-time-s");
  if (!max_time) return base::Error{max_time.error()};
  const auto max_time_s = parseExactNumber(max_time.value());
  if (!max_time_s) return fail("max-time-s: " + max_time_s.error());
  plan.max_sim_time_s = max_time_s.value();
  const auto worlds = take("worlds");
  if (!worlds) return base::Error{worlds.error()};
  plan.worlds = splitCommas(worlds.value());
  if (plan.worlds.empty()) return fail("worlds: none");
  const auto models = take("models");
  if (!models) return base::Error{models.error()};
  for (const std::string& m : splitCommas(models.value())) {
    const auto p = learning::parseModelPolicy(m);
    if (!p) return fail("models: " + p.error());
    plan.policies.push_back(p.value());
  }
  if (plan.policies.empty()) return fail("models: none");
  const auto variants = take("variants");
  if (!variants) return base::Error{variants.error()};
  plan.variants = splitCommas(variants.value());
  for (const std::string& v : plan.variants)
    if (!variantWorld(v)) return fail("variants: '" + v + "' is no camera variant");
  if ((experiment == "camera-ablation") == plan.variants.empty())
    return fail("variants: camera-ablation has some, the others none");
  const auto lights = take("lights");
  if (!lights) return base::Error{lights.error()};
  for (const std::string& name : splitCommas(lights.value())) {
    const auto it = std::find_if(kAllTestLights.begin(), kAllTestLights.end(),
                                 [&](TestLight l) { return testLightName(l) == name; });
    if (it == kAllTestLights.end()) return fail("lights: '" + name + "' is no test light");
    plan.lights.push_back(*it);
  }
  auto digests = reader.worldDigests(plan.worlds);
  if (!digests) return base::Error{digests.error()};
  plan.world_digests = std::move(digests).value();
  return plan;
}

ExperimentOutputs rowOutputs(const RowPlan& plan, const std::vector<ExperimentRow>& rows) {
  ExperimentOutputs out;
  const std::string& name = plan.experiment;
  ExperimentTables tables;
  std::string runs;
  if (name == "table1") {
    tables = table1Tables(plan.worlds, plan.policies, rows, plan.trials);
    runs = runsCsv(rows);
  } else if (name == "table2") {
    tables = table2Tables(plan.worlds, rows, plan.trials);
    runs = runsCsv(rows);
  } else if (name == "camera-ablation") {
    tables = cameraAblationTables(plan.variants, plan.worlds, rows, plan.trials);
    runs = cameraAblationRunsCsv(rows);
  } else {
    tables = generalisationTables(plan.worlds, plan.policies, plan.lights, rows, plan.trials);
    runs = generalisationRunsCsv(plan.lights, rows);
  }
  out.tables = {
      {name + ".md", tables.markdown}, {name + ".csv", tables.csv}, {name + "-runs.csv", runs}};
  out.markdown = tables.markdown;
  std::string timings = "world,model,variant,seed,wall_time_s\n";
  for (const ExperimentRow& r : rows)
    timings += r.job.label + "," + std::string(learning::modelPolicyName(r.job.policy)) + "," +
               r.job.variant + "," + std::to_string(r.job.seed) + "," + exactNumber(r.wall_time_s) +
               "\n";
  out.timings = {name + "-timings.csv", timings};
  return out;
}

}  // namespace autochroma::app
