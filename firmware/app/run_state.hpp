// Which state directory a `run` keeps, and opening it (docs/state.md).
//
// A robot keeps its state by default: a robot description names a directory
// (robot_file::stateDir(): /var/lib/autochroma unless it says otherwise), and
// a crash or a reboot resumes from the last validated colour. A simulator run keeps none unless
// --state-dir is given: it is an experiment, whose results would be mixed
// with an earlier one's if it silently resumed, and a laptop user cannot
// write /var/lib without root. --fresh starts over in whichever directory is
// chosen; with none it is an error rather than silently nothing.
#pragma once

#include <memory>
#include <string>

#include "app/cli_args.hpp"
#include "app/learning_run.hpp"
#include "app/state_keeper.hpp"
#include "base/expected.hpp"
#include "state/journal.hpp"

namespace autochroma::app {

struct StateChoice {
  std::string dir;  // empty: no state kept
  bool fresh = false;
};

// From --state-dir DIR and --fresh; `robot_default` is the robot
// description's directory ("" with no description).
base::Expected<StateChoice> chooseStateDir(const Args& args, const std::string& robot_default);

// Opens the chosen directory (none: nullptr), prints what it found, and
// makes `options` start from the restored colours. Fails, naming the file,
// for a state of another world or a directory that cannot be used.
base::Expected<std::unique_ptr<StateKeeper>> openRunState(const StateChoice& choice,
                                                          const state::WorldIdentity& identity,
                                                          RunOptions& options);

}  // namespace autochroma::app
