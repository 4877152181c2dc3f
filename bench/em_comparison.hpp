// What freespace_bench's EM benchmarks need beyond Google Benchmark to put
// ours, cv::ml::EM and scikit-learn in one table: CPU time per fit of each
// repetition (so one benchmark can quote another's median as a counter, and
// the footer can subtract two fixed-iteration fits into a per-iteration
// cost), the samples as a .npy file for scripts/sklearn-em-baseline, and that
// script's medians read back.
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::bench::em {

// CPU seconds of this process (all threads), like benchmark's CPU time.
double cpuSeconds();

// One benchmark's fits (e.g. key "ours-fixed/6/12"): the CPU seconds per fit
// of each repetition, and the likelihood and E-steps of its last fit.
struct FitRecord {
  std::vector<double> cpu_s;
  double mean_ll = 0;
  int e_steps = 0;  // of the whole fit, every restart
};
void recordFit(const std::string& key, double cpu_s, double mean_ll, int e_steps);
const FitRecord* findFit(const std::string& key);
std::optional<double> medianFitSeconds(const std::string& key);

// N x d little-endian float64 in C order, NumPy's .npy format 1.0.
base::Status writeSamplesNpy(const freespace::SampleMatrix& samples, const std::string& path);

// scripts/sklearn-em-baseline --out: its medians of CPU seconds per fit.
struct SklearnBaseline {
  std::string header;
  struct Fit {
    double cpu_s = 0;
    int e_steps = 0;
    double mean_ll = 0;
  };
  std::map<int, Fit> defaults;               // by K
  std::map<std::pair<int, int>, Fit> fixed;  // by (K, E-steps)
};
base::Expected<SklearnBaseline> readSklearnBaseline(const std::string& path);

// The table of default fits and per-iteration costs, ours against cv::ml::EM
// and (when given) scikit-learn. Per iteration is the difference of the fits
// with `long_e` and `short_e` E-steps over long_e - short_e.
void printComparison(std::ostream& out, std::span<const int> ks, int short_e, int long_e,
                     const SklearnBaseline* sklearn);

}  // namespace autochroma::bench::em
