// `experiment freespace-constancy` in shards (experiment_shard.hpp): a
// trial (one seed in both mazes: every setting's automatic F and oracle
// grid) as a record, and the plan (seeds from 101) as shard settings. The
// picture, drawn by the trial of the first seed only, travels as a side file
// beside the shard file, named in the record with its size and CRC-32.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_shard.hpp"
#include "app/sim/freespace_constancy_trial.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

// `picture`: "" or "NAME SIZE crc32 XXXXXXXX" of the side file.
std::string constancyRecord(const ConstancyTrial& trial, const std::string& picture);
struct ConstancyRecord {
  ConstancyTrial trial;  // without its picture
  std::string picture;   // as written
};
base::Expected<ConstancyRecord> parseConstancyRecord(const std::string& fields);

// "NAME SIZE crc32 XXXXXXXX" of these bytes.
std::string sideFileDescription(const std::string& name, const std::string& bytes);
// The bytes of the side file a record names, from `dir`, checked against
// its size and CRC-32.
base::Expected<std::string> readSideFile(const std::string& dir, const std::string& description);

// The plan's settings are freeSpaceSettings' (freespace_shard.hpp): trials,
// the first seed and the two worlds' digests.

}  // namespace autochroma::app
