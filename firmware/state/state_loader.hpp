// Opening a state directory: every file verified before anything in it is
// used (state_directory.hpp says what is trusted; docs/state.md the cases).
#pragma once

#include "base/expected.hpp"
#include "state/state_directory.hpp"

namespace autochroma::state {

class StateLoader {
 public:
  StateLoader(StateDirectory& dir, const WorldIdentity& identity, RestoredState& out)
      : dir_(dir), identity_(identity), out_(out) {}

  // Fails only where the run must not go on: a state of another world, or a
  // file that cannot be read or rewritten. Damage is a notice, not a failure.
  base::Status load();

 private:
  void removeTemporaries();
  base::Status loadJournal();
  void loadModels();
  void sweepModelFiles();
  void loadParams();
  void checkColorMap();
  // The journal rewritten from what was trusted: without the damaged entries,
  // and with the colours whose model could not be trusted marked forgotten,
  // so that the next open finds a clean directory.
  base::Status rewriteJournal();
  void notice(std::string line) { out_.notices.push_back(std::move(line)); }

  StateDirectory& dir_;
  const WorldIdentity& identity_;
  RestoredState& out_;
  bool journal_untrusted_ = false;  // none of it (its header failed)
  bool journal_damaged_ = false;    // some entries failed
  std::vector<int> untrusted_colors_;
};

}  // namespace autochroma::state
