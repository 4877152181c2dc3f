// The tables `autochroma experiment table1|table2` writes, from the runs'
// rows: kept apart from running them so that their arithmetic (means, worst
// and best, the ground-truth baseline) is tested on rows made up for it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/sim/localization_test.hpp"
#include "app/sim/test_lighting.hpp"
#include "learning/color_learner.hpp"
#include "world.pb.h"

namespace autochroma::app {

// One learning run of an experiment.
struct ExperimentJob {
  std::string world_path;
  std::string label;  // world or config name
  learning::ModelPolicy policy = learning::ModelPolicy::kGaussHist;
  uint64_t seed = 1;
  bool localize = false;
  // camera-ablation: the variant's name and the world it learns and is
  // scored in, made from the loaded one. Unset: the world as loaded.
  std::string variant{};
  std::function<world::World(const world::World&)> adapt_world{};
  // generalisation: the lights to score the learnt and the ground-truth map
  // under besides the learning one.
  std::vector<TestLight> test_lights{};
  double max_sim_time_s = 900.0;
};

// A map's accuracy on the test views under one test light.
struct LitAccuracy {
  TestLight light = TestLight::kSame;
  double accuracy = 0;     // the learnt map, fraction
  double gt_accuracy = 0;  // the ground-truth map built under the learning light
};

// What came of it.
struct ExperimentRow {
  ExperimentJob job;
  bool ok = false;
  std::string error;
  bool finished = false;
  bool planning_success = false;
  double accuracy = 0;  // fraction
  size_t storage = 0;
  double sim_time_s = 0, wall_time_s = 0;
  LocalizationSummary loc;
  // The same test with the ground-truth map (the paper's hand-labelled one):
  // the baseline the learnt map's error is judged against.
  LocalizationSummary baseline_loc;
  // The ground-truth map's accuracy on the same test views, and how many of
  // the world's colours the run learnt.
  double gt_accuracy = 0;
  int colors_learnt = 0, colors_total = 0;
  std::vector<LitAccuracy> lit;  // one per job.test_lights, in that order
};

struct Stat {
  double mean = 0, sd = 0, min = 0, max = 0;  // sd: sample standard deviation
};
Stat stat(const std::vector<double>& v);

struct ExperimentTables {
  std::string markdown;
  std::string csv;
};

// One row per run, every field but the wall-clock time (it differs between
// any two runs: rowOutputs writes it to <experiment>-timings.csv instead).
std::string runsCsv(const std::vector<ExperimentRow>& rows);

// Accuracy (mean ± sd over the trials) and storage per world and model, in
// the order given.
ExperimentTables table1Tables(const std::vector<std::string>& worlds,
                              const std::vector<learning::ModelPolicy>& policies,
                              const std::vector<ExperimentRow>& rows, int trials);

// Per configuration: planning success and the localisation error with the
// learnt and the ground-truth map; then worst, best, the average and the
// learnt-to-ground-truth ratio. A run that failed (not ok) counts as a
// planning failure.
ExperimentTables table2Tables(const std::vector<std::string>& configs,
                              const std::vector<ExperimentRow>& rows, int trials);

}  // namespace autochroma::app
