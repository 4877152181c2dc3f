// What `autochroma run` writes: report.json (machines), report.md (people) and
// models.textproto (each colour's model), from one learning run and its
// evaluation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "app/run_output.hpp"
#include "app/sim/evaluation.hpp"
#include "app/sim/localization_test.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

struct RunReport {
  std::string world;
  std::string model;  // gausshist, allgauss, allhist
  uint64_t seed = 0;
  const RunResult* run = nullptr;
  AccuracyResult accuracy;           // learnt map
  AccuracyResult baseline_accuracy;  // ground-truth ("hand-labelled") map
  size_t baseline_storage_bytes = 0;
  bool planning_success = false;  // every localisation colour learnt
  std::vector<std::string> localization_colors;
  LocalizationSummary localization;
  LocalizationSummary baseline_localization;
  double wall_time_s = 0.0;  // the whole command, evaluation included
};

size_t totalStorage(const RunResult& run);
std::string reportJson(const RunReport& report);
std::string reportMarkdown(const RunReport& report);
// printf of up to four numbers into a string, for the tables and reports.
std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0);

}  // namespace autochroma::app
