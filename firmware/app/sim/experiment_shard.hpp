// An experiment's trials spread over machines (issue 29, item 5).
// `experiment NAME --shard I/N` runs the trials of the experiment's plan whose
// index modulo N is I - 1 and writes DIR/NAME.shard-I-of-N.txt; `experiment
// merge DIR...` reads the shard files back, checks that they belong together,
// and builds the tables from every trial's record, with the same function the
// unsharded run uses.
//
// A shard file (format version 1) is text:
//   autochroma-experiment-shard 1
//   experiment table1
//   setting KEY VALUE        every option that changes a result, in order
//   ...
//   shard I/N
//   trials T                 the whole plan's trial count
//   records R                this shard's, then R lines
//   trial=INDEX<TAB>...      one record per trial (experiment_record.hpp)
//   end
// Errors name the file and line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::app {

inline constexpr int kShardFormatVersion = 1;
inline constexpr int kMaxShards = 10000;

struct ShardSpec {
  int index = 1;  // 1-based
  int count = 1;
};

// "I/N" with 1 <= I <= N <= kMaxShards.
base::Expected<ShardSpec> parseShardSpec(std::string_view text);
inline bool inShard(size_t trial, const ShardSpec& shard) {
  return trial % static_cast<size_t>(shard.count) == static_cast<size_t>(shard.index - 1);
}
// "NAME.shard-I-of-N.txt".
std::string shardFileName(const std::string& experiment, const ShardSpec& shard);

struct ShardSetting {
  std::string key, value;
  std::string path;  // where it was read, for errors
  int line = 0;
};

// Reads an experiment's settings back in the order it wrote them. Errors name
// the file and line of the setting last taken.
class SettingsReader {
 public:
  // `settings` must outlive the reader.
  explicit SettingsReader(const std::vector<ShardSetting>& settings) : settings_(settings) {}
  // The next setting's value, which must be `key`.
  base::Expected<std::string> take(const std::string& key);
  // The `trials` setting: a positive integer.
  base::Expected<int> trials();
  // The remaining settings: "world:NAME" for each of `worlds` in order, with
  // the world's digest as the value.
  base::Expected<std::vector<std::string>> worldDigests(const std::vector<std::string>& worlds);
  base::Error fail(const std::string& message) const;

 private:
  const std::vector<ShardSetting>& settings_;
  size_t next_ = 0;
  const ShardSetting* last_ = nullptr;
};

// A trial's record: its index and the fields after `trial=INDEX`.
struct ShardRecord {
  size_t trial = 0;
  std::string fields;
  std::string path;
  int line = 0;
};

struct ShardFile {
  std::string path;
  std::string experiment;
  std::vector<ShardSetting> settings;
  ShardSpec shard;
  int shard_line = 0;
  size_t trials = 0;
  std::vector<ShardRecord> records;
};

// The text of a shard file. `settings` are (key, value); a key has no space.
std::string shardFileText(const std::string& experiment,
                          const std::vector<std::pair<std::string, std::string>>& settings,
                          const ShardSpec& shard, size_t trials,
                          const std::vector<std::pair<size_t, std::string>>& records);

// Parses and checks one file on its own: the header, each record's index in
// range and in this shard, each index once, and every index of the shard.
base::Expected<ShardFile> parseShardFile(const std::string& path, std::string_view text);

struct MergedShards {
  std::string experiment;
  std::vector<ShardSetting> settings;  // the first file's
  size_t trials = 0;
  std::vector<ShardRecord> records;  // by trial index, every one once
};

// Checks that the files belong together (one experiment, the same settings,
// trial count and shard count, each shard once) and puts the records in
// trial order.
base::Expected<MergedShards> mergeShards(const std::vector<ShardFile>& files);

// Every NAME.shard-I-of-N.txt in the directories among `paths`, and the
// files named; read and parsed.
base::Expected<std::vector<ShardFile>> readShardFiles(const std::vector<std::string>& paths);

}  // namespace autochroma::app
