// A main() for our Google Benchmark binaries that ends with a summary: each
// measured median, the target the issue sets, and the ratio against a
// straightforward baseline measured in the same run.
#pragma once

#include <functional>
#include <ostream>
#include <span>
#include <string>

namespace autochroma::bench {

struct Comparison {
  std::string name;       // benchmark name as registered, with its arguments
  std::string baseline;   // "" for none
  double target_ns = 0;   // upper bound on the median; 0 for none
  double per_items = 1;   // divide by this to report per-item time (e.g. pixels)
  std::string item = "";  // unit of per-item time, e.g. "pixel"
};

// Runs the registered benchmarks, then prints the summary and `footer`.
// Returns non-zero only when benchmark arguments are bad: missing a target is
// reported, not fatal, so `make bench` always prints every figure.
int runWithSummary(int argc, char** argv, std::span<const Comparison> comparisons,
                   const std::function<void(std::ostream&)>& footer = {});

}  // namespace autochroma::bench
