#include "bench_support.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <iostream>
#include <map>

namespace autochroma::bench {
namespace {

// Keeps the median of each benchmark (or its single run, without repetitions).
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      const double ns =
          run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e9;
      const std::string name = run.run_name.str();
      // A benchmark that failed (SkipWithError: a missing world file, a bad
      // fixture) times nothing; its 0 ns must not read as a target met.
      if (run.error_occurred) {
        errors_[name] = run.error_message;
        continue;
      }
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        medians_[name] = ns;
      } else if (run.run_type == Run::RT_Iteration && !medians_.count(name)) {
        single_[name] = ns;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  const std::string* error(const std::string& name) const {
    const auto it = errors_.find(name);
    return it == errors_.end() ? nullptr : &it->second;
  }

  bool find(const std::string& name, double& ns) const {
    if (auto it = medians_.find(name); it != medians_.end()) {
      ns = it->second;
      return true;
    }
    if (auto it = single_.find(name); it != single_.end()) {
      ns = it->second;
      return true;
    }
    return false;
  }

 private:
  std::map<std::string, double> medians_;
  std::map<std::string, double> single_;
  std::map<std::string, std::string> errors_;
};

std::string formatNs(double ns) {
  char buf[32];
  if (ns >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.3f ms", ns / 1e6);
  } else if (ns >= 1e3) {
    std::snprintf(buf, sizeof buf, "%.2f us", ns / 1e3);
  } else {
    std::snprintf(buf, sizeof buf, "%.3f ns", ns);
  }
  return buf;
}

}  // namespace

int runWithSummary(int argc, char** argv, std::span<const Comparison> comparisons,
                   const std::function<void(std::ostream&)>& footer) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::cout << "\nSummary (medians of CPU time; ratio = baseline / this, higher is faster)\n";
  std::printf("%-34s %12s %14s %12s %9s %8s\n", "benchmark", "median", "per item", "target",
              "ratio", "met");
  for (const Comparison& c : comparisons) {
    double ns = 0;
    if (const std::string* error = reporter.error(c.name)) {
      std::printf("%-34s %12s %14s %12s %9s %8s  (%s)\n", c.name.c_str(), "failed", "-", "-", "-",
                  "NO", error->c_str());
      continue;
    }
    if (!reporter.find(c.name, ns)) {
      std::printf("%-34s %12s\n", c.name.c_str(), "not run");
      continue;
    }
    std::string per_item = "-";
    if (!c.item.empty()) per_item = formatNs(ns / c.per_items) + "/" + c.item;
    std::string ratio = "-";
    double base = 0;
    if (!c.baseline.empty() && reporter.find(c.baseline, base)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1fx", base / ns);
      ratio = buf;
    }
    const std::string target = c.target_ns > 0 ? formatNs(c.target_ns) : "-";
    const char* met = c.target_ns > 0 ? (ns <= c.target_ns ? "yes" : "NO") : "-";
    std::printf("%-34s %12s %14s %12s %9s %8s\n", c.name.c_str(), formatNs(ns).c_str(),
                per_item.c_str(), target.c_str(), ratio.c_str(), met);
  }
  if (footer) footer(std::cout);
  return 0;
}

}  // namespace autochroma::bench
