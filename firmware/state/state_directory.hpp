// A state directory (docs/state.md): what the robot has learnt, kept so that
// a crash, a kill or a power cut loses no validated colour, and the next run
// resumes from the last one (ARCHITECTURE.md's reliability rules).
//
// Opening verifies every file (state_loader.cpp). A corrupt or truncated one
// is reported in one line naming the file and the byte, moved into corrupt/
// and never used; what can still be trusted is. A state of another world is
// refused whole: nothing is moved, and the error says to pass --fresh or use
// another directory.
//
// Saving a validated colour writes its model file, then the journal (the
// commit: once it is renamed into place the colour is saved), then removes
// the colour's previous model file. A model file is named by its journal
// entry's sequence number, so the entry that is committed always finds its
// own file, whichever moment a kill picks; a file no entry names is a save
// cut short and is removed on the next open.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/pose.hpp"
#include "learning/color_ledger.hpp"
#include "state/journal.hpp"
#include "state/state_layout.hpp"
#include "vision/color_map.hpp"
#include "vision/color_model.hpp"

namespace autochroma::state {

// What opening found.
struct RestoredState {
  std::vector<learning::RestoredColor> colors;  // validated, with a sound model file each
  std::optional<std::string> params_text;       // params.bin's NAME=VALUE lines
  size_t journal_entries = 0;                   // trusted entries
  // Where the robot stood at the last validation: a resumed run makes its
  // first choice of colour from there, as the interrupted run would have.
  std::optional<hal::Pose2D> plan_from;
  // One line each: a file set aside (where, and why), a colour to learn
  // again, leftovers removed. No "state:" prefix; the caller adds its own.
  std::vector<std::string> notices;
  bool fresh = false;  // --fresh removed an earlier state
};

class StateDirectory {
 public:
  // Opens `dir` (created if missing) for `identity` and holds it (a second
  // firmware on the same directory is refused). `fresh` first removes the
  // state in it (corrupt/ stays). Fails for a state of another world, a
  // directory that cannot be created, read or written, or one held already.
  static base::Expected<std::unique_ptr<StateDirectory>> open(const std::string& dir,
                                                              const WorldIdentity& identity,
                                                              bool fresh, RestoredState& restored);
  ~StateDirectory();
  StateDirectory(const StateDirectory&) = delete;
  StateDirectory& operator=(const StateDirectory&) = delete;

  // `color` validated with `model` (learnt) and `record`, the robot at
  // `pose`, saved at `wall_unix_s`. On an error the journal is as it was.
  base::Status commitValidated(int color, const vision::ColorModel& model,
                               const learning::ColorRecord& record, const hal::Pose2D& pose,
                               int64_t wall_unix_s);
  // An operator's relearn: the colour is no longer known.
  base::Status commitForgotten(int color, int64_t wall_unix_s);
  // Writes params.bin unless it holds `text` already.
  base::Status saveParams(const std::string& text);
  // colormap.bin: derived from the models, never read back to restore.
  base::Status saveColorMap(const vision::ColorMap& map);
  // Moves a file into corrupt/; the line says where, after `why`.
  std::string setAside(const std::string& relative, const std::string& why);

  const StateLayout& layout() const { return layout_; }
  const Journal& journal() const { return journal_; }

 private:
  StateDirectory(StateLayout layout, int lock_fd) : layout_(std::move(layout)), lock_fd_(lock_fd) {}
  friend class StateLoader;

  StateLayout layout_;
  int lock_fd_ = -1;
  Journal journal_;
  uint32_t next_sequence_ = 0;
  // Per colour, the model file its newest entry names ("" if none).
  std::vector<std::string> model_files_;
  std::string saved_params_;
  bool has_saved_params_ = false;
};

}  // namespace autochroma::state
