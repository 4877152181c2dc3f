// Where each file of a state directory lives, and the two things done to a
// file that cannot be trusted or is left over:
//
//   DIR/journal.bin           validated colours (journal.hpp): the commit point
//   DIR/models/NAME-SEQ.bin   a colour's model (model_file.hpp), named by the
//                             sequence number of the journal entry that saved it
//   DIR/params.bin            the robot parameters of the run, as NAME=VALUE text
//   DIR/colormap.bin          the map built from the validated models
//                             (vision/color_map_file.hpp), for `segment --map`
//   DIR/corrupt/              files set aside: FILE.N, N counting up from 1
//   DIR/lock                  held (flock) while a firmware uses the directory
//
// A save's temporary files (base/atomic_file.hpp: FILE.tmp.XXXXXX) are only
// ever half-written leftovers of a kill, and are removed on open.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "base/expected.hpp"

namespace autochroma::state {

class StateLayout {
 public:
  explicit StateLayout(std::string dir) : dir_(std::move(dir)) {}

  const std::string& dir() const { return dir_; }
  std::string journal() const { return dir_ + "/journal.bin"; }
  std::string params() const { return dir_ + "/params.bin"; }
  std::string colorMap() const { return dir_ + "/colormap.bin"; }
  std::string modelsDir() const { return dir_ + "/models"; }
  std::string corruptDir() const { return dir_ + "/corrupt"; }
  std::string lock() const { return dir_ + "/lock"; }
  // Relative to dir(): "models/green-3.bin". Characters a file name should
  // not hold become '_' (colour names are [a-z0-9_-] in practice).
  static std::string modelFile(const std::string& color, uint32_t sequence);
  std::string path(const std::string& relative) const { return dir_ + "/" + relative; }

 private:
  std::string dir_;
};

// The sequence number in a model file's name ("green-3.bin" -> 3), or nothing
// for a name that is not a model file's.
std::optional<uint32_t> modelFileSequence(const std::string& file_name);
// Whether a name is a save's temporary file.
bool isTemporaryFile(const std::string& file_name);

// Moves DIR/`relative` into DIR/corrupt/ as "<relative, '/' as '_'>.N" with
// the first free N, and returns the new path.
base::Expected<std::string> setAside(const StateLayout& layout, const std::string& relative);

}  // namespace autochroma::state
