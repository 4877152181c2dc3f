// `autochroma run --trace DIR`: why a colour was or was not learnt, for the
// people tuning the learner. One CSV row a frame (state, believed and true
// pose, the predicted and the sampled box) and a picture at every Valid()
// check and every colour given up: the frame with both boxes drawn, beside its
// segmentation; and one at each of the times asked for (--trace-at).
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/sim/sim_learning_run.hpp"
#include "base/expected.hpp"
#include "planning/world_model.hpp"

namespace autochroma::app {

class RunTrace {
 public:
  // Creates DIR and DIR/trace.csv.
  static base::Expected<std::unique_ptr<RunTrace>> open(const std::string& dir,
                                                        const planning::WorldModel& world);
  ~RunTrace();
  RunTrace(const RunTrace&) = delete;
  RunTrace& operator=(const RunTrace&) = delete;

  void onFrame(const SimFrame& frame);
  // Also a picture at the first frame at or after each of these simulated
  // times (seconds).
  void snapshotAt(std::vector<double> times_s);

 private:
  RunTrace(std::string dir, std::FILE* csv, const planning::WorldModel& world);
  void snapshot(const SimFrame& frame, const std::string& why);

  std::string dir_;
  std::FILE* csv_;
  const planning::WorldModel& world_;
  std::string last_path_;
  int last_color_ = -1;
  int snapshots_ = 0;
  std::vector<double> snapshot_times_s_;  // sorted; the next one first
  size_t next_snapshot_ = 0;
};

}  // namespace autochroma::app
