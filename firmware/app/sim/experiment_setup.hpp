// Every experiment's command-line settings (experiment_command.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/sim/experiment_shard.hpp"

namespace autochroma::app {

struct ExperimentSetup {
  std::string worlds;  // the worlds directory
  std::string out;
  int trials = 1;
  int jobs = 1;
  // Filters for a cheaper run (tests): world names, camera variants, models.
  // Empty: all.
  std::vector<std::string> only_worlds, variants, models;
  double max_sim_time_s = 900.0;
  // illumination: robot seconds of work after the change, and under
  // constant light after learning; 0 keeps the experiment's defaults.
  double watch_s = 0.0;
  double constant_watch_s = 0.0;
  // --shard I/N: run only the plan's trials of that shard and write their
  // records (experiment_shard.hpp) instead of the tables.
  std::optional<ShardSpec> shard;
};

}  // namespace autochroma::app
