// How long `autochroma run` takes to stop on SIGTERM: from the signal to the
// process's exit, with all motion stopped, the map, the models and the state
// written (issue 24's target: at most 200 ms). Each iteration starts a run
// on the simulated lab paced by the wall clock, waits until the robot is
// walking to its first colour, signals it, and times the exit. Manual time:
// only the stop is measured, not the start-up.
#include <benchmark/benchmark.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "support/child_process.hpp"

namespace autochroma::bench {
namespace {

void BM_StopOnSigterm(benchmark::State& state) {
  const std::string out =
      (std::filesystem::temp_directory_path() / "autochroma-signal-stop-bench").string();
  for (auto _ : state) {
    testing::ChildProcess child({AUTOCHROMA_BINARY, "run", "--world",
                                 AUTOCHROMA_WORLDS_DIR "/lab.textproto", "--realtime",
                                 "--skip-localization", "--out", out});
    if (!child.waitForLine("LearningColor > Moving", std::chrono::seconds(30))) {
      state.SkipWithError("the run never reached Moving");
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    child.signal(SIGTERM);
    const int status = child.wait();
    const auto stopped = std::chrono::steady_clock::now();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("the run did not exit 0 on SIGTERM");
      return;
    }
    state.SetIterationTime(std::chrono::duration<double>(stopped - start).count());
  }
}
BENCHMARK(BM_StopOnSigterm)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace autochroma::bench

BENCHMARK_MAIN();
