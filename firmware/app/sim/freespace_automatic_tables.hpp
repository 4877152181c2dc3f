// The tables of `experiment freespace` that put the automatic choices
// (freespace_automatic.hpp) beside the best setting picked on the test views,
// per maze x classifier x colour space, with the settings chosen and the gap.
#pragma once

#include <string>
#include <vector>

#include "app/sim/freespace_automatic.hpp"

namespace autochroma::app {

// The best fixed (n, Θ) of one maze and setting, by mean F over the runs on
// the test views: what no robot can know.
struct OracleCell {
  double mean = -1.0;  // < 0: no run
  double sd = 0.0;
  int n = 0;
  double theta = 0.0;
};

struct AutomaticRun {
  int maze = 0;  // 0 normal, 1 coloured
  const AutomaticChoices* choices = nullptr;
};

struct AutomaticTables {
  std::string markdown;
  std::string csv;  // maze,classifier,space,... one row per maze x setting and per maze overall
};

// `oracle[m][s]`: maze m, sweepSettings() entry s. `with_cpu`: a column of
// the selection's CPU time, which differs between any two runs (`experiment
// freespace` leaves it out and writes it to freespace-timings.csv, so that
// merged shards give the tables of one run byte for byte).
AutomaticTables automaticTables(const std::vector<AutomaticRun>& runs,
                                const std::vector<std::vector<OracleCell>>& oracle,
                                const std::vector<std::string>& maze_names, bool with_cpu = true);

}  // namespace autochroma::app
