// The line `run` prints at each state change, as `replay` prints it too, so
// that a replay's output can be compared with the run's line for line.
#pragma once

#include <cstdio>
#include <string>

#include "app/learning_run.hpp"

namespace autochroma::app {

inline std::string stateLine(const StateChange& s) {
  std::string bar = "[";
  for (int i = 0; i < s.total; ++i)
    bar += i < s.learnt ? '#' : '-';
  bar += "] " + std::to_string(s.learnt) + "/" + std::to_string(s.total);
  const int size = std::snprintf(nullptr, 0, "%7.1f s  %-52s %-10s %s", s.sim_time_s,
                                 s.path.c_str(), s.color.c_str(), bar.c_str());
  std::string line(static_cast<size_t>(size) + 1, '\0');
  std::snprintf(line.data(), line.size(), "%7.1f s  %-52s %-10s %s", s.sim_time_s, s.path.c_str(),
                s.color.c_str(), bar.c_str());
  line.pop_back();
  return line;
}

}  // namespace autochroma::app
