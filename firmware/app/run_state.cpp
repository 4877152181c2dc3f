#include "app/run_state.hpp"

#include <cstdio>

namespace autochroma::app {

base::Expected<StateChoice> chooseStateDir(const Args& args, const std::string& robot_default) {
  StateChoice choice;
  choice.dir = args.get("state-dir", robot_default);
  choice.fresh = args.has("fresh");
  if (args.options.count("state-dir") != 0 && choice.dir.empty())
    return base::Error{"--state-dir: needs a directory"};
  if (choice.fresh && choice.dir.empty())
    return base::Error{"--fresh: no state directory to start over in (give --state-dir DIR)"};
  return choice;
}

base::Expected<std::unique_ptr<StateKeeper>> openRunState(const StateChoice& choice,
                                                          const state::WorldIdentity& identity,
                                                          RunOptions& options) {
  if (choice.dir.empty()) return std::unique_ptr<StateKeeper>();
  auto keeper = StateKeeper::open(choice.dir, identity, choice.fresh, [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  });
  if (!keeper) return base::Error{"--state-dir: " + keeper.error()};
  std::printf("%s\n", keeper.value()->banner().c_str());
  std::fflush(stdout);
  options.restored = keeper.value()->restored();
  options.plan_from = keeper.value()->planFrom();
  return std::move(keeper).value();
}

}  // namespace autochroma::app
