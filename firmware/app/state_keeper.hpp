// A run's state directory kept up to date (firmware/state/, docs/state.md):
// the RunHook that saves each colour the moment it is validated, and the
// run's parameters, so that a crash, a kill or a power cut loses no colour
// validated before it, and the next run resumes from them.
//
// It watches the ledger once per control step: a colour whose validated
// model (ColorLedger::validated(), never a refinement still to pass Valid())
// or record differs from what was saved is committed, and one no longer
// known (an operator's relearn) is journalled as forgotten. The colour map
// built from the validated models follows each commit. The run's end,
// whatever ends it (Done, the time limit, a signal that stops the loop),
// saves whatever the last step left.
//
// A save that fails (a full disk) is reported once and tried again a second
// or so later (kRetrySteps control steps) and at the end; if the state is
// still behind the run then, error() says why and the run's exit is non-zero.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "base/expected.hpp"
#include "state/state_directory.hpp"

namespace autochroma::app {

class StateKeeper final : public RunHook {
 public:
  using LineSink = std::function<void(const std::string&)>;  // one line, no newline

  // Opens `dir` for a run of `identity` (fresh: starting over). Each notice
  // (a file set aside, leftovers removed) goes to `sink` as "state: ...".
  static base::Expected<std::unique_ptr<StateKeeper>> open(const std::string& dir,
                                                           const state::WorldIdentity& identity,
                                                           bool fresh, LineSink sink);

  // The colours the run starts with known (RunOptions::restored), and where
  // the first colour is planned from (RunOptions::plan_from).
  const std::vector<learning::RestoredColor>& restored() const { return restored_.colors; }
  const std::optional<hal::Pose2D>& planFrom() const { return restored_.plan_from; }
  // What opening found: "state: resumed 5/9 colours from DIR (journal 5
  // entries): green, ...", or a new or fresh state.
  std::string banner() const;
  // Why the state is behind the run ("" if the last attempt saved everything).
  const std::string& error() const { return error_; }
  static constexpr int kRetrySteps = 30;

  // A resumed run's saved parameters over the run's (this hook goes last).
  void configure(color_learning::ColorLearningParams& params,
                 planning::PlannerWeights& weights) override;
  void onRunStart(const RunScope& scope) override;
  void onStep() override { sync(); }
  void onRunEnd(const RunResult& result) override;

 private:
  StateKeeper(std::unique_ptr<state::StateDirectory> dir, state::RestoredState restored,
              LineSink sink);
  // Commits every colour whose validated model changed since it was saved.
  void sync();
  void saveColorMap();
  void report(const std::string& line) const;
  void failed(const std::string& what);

  // What was last committed of a colour.
  struct Saved {
    bool known = false;
    size_t kind = 0;  // ColorModel's variant index
    learning::ColorRecord record;
  };

  std::unique_ptr<state::StateDirectory> dir_;
  state::RestoredState restored_;
  LineSink sink_;
  std::optional<RunScope> scope_;
  std::vector<Saved> saved_;
  std::string params_text_;      // the run's parameters, as params.bin holds them
  bool params_pending_ = false;  // params.bin not yet saved for this run
  bool map_stale_ = false;       // colormap.bin lags the journal
  std::string error_;            // of the last sync
  std::string last_reported_;    // a failure is reported once, not every retry
  int retry_in_steps_ = 0;
};

}  // namespace autochroma::app
