#include "app/sim/experiment_shard.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <system_error>

namespace autochroma::app {
namespace {

const std::string kMagic = "autochroma-experiment-shard";

base::Expected<long long> parseCount(std::string_view text) {
  long long value = 0;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(text.data(), last, value);
  if (text.empty() || ec != std::errc() || end != last || value < 0)
    return base::Error{"'" + std::string(text) + "' is not a count"};
  return value;
}

std::string where(const std::string& path, int line) {
  return path + ":" + std::to_string(line);
}

std::string at(const std::string& path, int line) {
  return where(path, line) + ": ";
}

base::Error errorAt(const std::string& path, int line, const std::string& message) {
  return base::Error{at(path, line) + message};
}

// The file's lines, without their line ends; a last line without one is a
// truncated file.
struct Lines {
  std::vector<std::string_view> lines;
  bool ends_with_newline = true;
};

Lines splitLines(std::string_view text) {
  Lines out;
  size_t at = 0;
  while (at < text.size()) {
    const size_t nl = text.find('\n', at);
    std::string_view line = text.substr(at, nl == std::string_view::npos ? nl : nl - at);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.lines.push_back(line);
    if (nl == std::string_view::npos) {
      out.ends_with_newline = false;
      break;
    }
    at = nl + 1;
  }
  return out;
}

// "KEYWORD VALUE" split at the first space.
std::pair<std::string_view, std::string_view> keyword(std::string_view line) {
  const size_t space = line.find(' ');
  if (space == std::string_view::npos) return {line, {}};
  return {line.substr(0, space), line.substr(space + 1)};
}

std::string shardName(const ShardSpec& s) {
  return std::to_string(s.index) + "/" + std::to_string(s.count);
}

}  // namespace

base::Expected<ShardSpec> parseShardSpec(std::string_view text) {
  const size_t slash = text.find('/');
  const auto bad = [&] {
    return base::Error{"'" + std::string(text) +
                       "' is not I/N with 1 <= I <= N <= " + std::to_string(kMaxShards)};
  };
  if (slash == std::string_view::npos) return bad();
  const auto i = parseCount(text.substr(0, slash));
  const auto n = parseCount(text.substr(slash + 1));
  if (!i || !n || i.value() < 1 || n.value() < i.value() || n.value() > kMaxShards) return bad();
  return ShardSpec{static_cast<int>(i.value()), static_cast<int>(n.value())};
}

std::string shardFileName(const std::string& experiment, const ShardSpec& shard) {
  return experiment + ".shard-" + std::to_string(shard.index) + "-of-" +
         std::to_string(shard.count) + ".txt";
}

std::string shardFileText(const std::string& experiment,
                          const std::vector<std::pair<std::string, std::string>>& settings,
                          const ShardSpec& shard, size_t trials,
                          const std::vector<std::pair<size_t, std::string>>& records) {
  std::string text = kMagic + " " + std::to_string(kShardFormatVersion) + "\n";
  text += "experiment " + experiment + "\n";
  for (const auto& [key, value] : settings)
    text += "setting " + key + (value.empty() ? "" : " " + value) + "\n";
  text += "shard " + shardName(shard) + "\n";
  text += "trials " + std::to_string(trials) + "\n";
  text += "records " + std::to_string(records.size()) + "\n";
  for (const auto& [trial, fields] : records) {
    text += "trial=" + std::to_string(trial);
    if (!fields.empty()) text += "\t" + fields;
    text += "\n";
  }
  text += "end\n";
  return text;
}

base::Expected<ShardFile> parseShardFile(const std::string& path, std::string_view text) {
  const Lines split = splitLines(text);
  const std::vector<std::string_view>& lines = split.lines;
  ShardFile file;
  file.path = path;
  size_t n = 0;  // the next line's index; its number is n + 1
  const auto line_no = [&] { return static_cast<int>(n + 1); };
  // The next line, which must begin with `word`; its value.
  const auto expect = [&](std::string_view word) -> base::Expected<std::string_view> {
    if (n >= lines.size())
      return errorAt(path, line_no(), "the file ends where '" + std::string(word) + "' belongs");
    const auto [k, v] = keyword(lines[n]);
    if (k != word)
      return errorAt(path, line_no(),
                     "'" + std::string(word) + "' expected, found '" +
                         std::string(lines[n].substr(0, std::min<size_t>(lines[n].size(), 40))) +
                         "'");
    return v;
  };

  const auto magic = expect(kMagic);
  if (!magic)
    return base::Error{at(path, 1) + "not an experiment shard file (it does not begin '" + kMagic +
                       "')"};
  if (magic.value() != std::to_string(kShardFormatVersion))
    return errorAt(path, 1,
                   "format version '" + std::string(magic.value()) + "'; this build reads " +
                       std::to_string(kShardFormatVersion));
  ++n;
  const auto experiment = expect("experiment");
  if (!experiment) return base::Error{experiment.error()};
  if (experiment.value().empty()) return errorAt(path, line_no(), "no experiment name");
  file.experiment = std::string(experiment.value());
  ++n;
  for (; n < lines.size() && keyword(lines[n]).first == "setting"; ++n) {
    const auto [key, value] = keyword(keyword(lines[n]).second);
    if (key.empty()) return errorAt(path, line_no(), "a setting without a name");
    for (const ShardSetting& s : file.settings)
      if (s.key == key)
        return errorAt(
            path, line_no(),
            "setting '" + std::string(key) + "' again (also line " + std::to_string(s.line) + ")");
    file.settings.push_back({std::string(key), std::string(value), path, line_no()});
  }
  const auto shard = expect("shard");
  if (!shard) return base::Error{shard.error()};
  const auto spec = parseShardSpec(shard.value());
  if (!spec) return errorAt(path, line_no(), "shard " + spec.error());
  file.shard = spec.value();
  file.shard_line = line_no();
  ++n;
  const auto trials = expect("trials");
  if (!trials) return base::Error{trials.error()};
  const auto trial_count = parseCount(trials.value());
  if (!trial_count) return errorAt(path, line_no(), "trials: " + trial_count.error());
  file.trials = static_cast<size_t>(trial_count.value());
  ++n;
  const auto records = expect("records");
  if (!records) return base::Error{records.error()};
  const auto record_count = parseCount(records.value());
  if (!record_count) return errorAt(path, line_no(), "records: " + record_count.error());
  const int records_line = line_no();
  ++n;
  std::map<size_t, int> seen;  // trial -> line
  for (long long r = 0; r < record_count.value(); ++r, ++n) {
    if (n >= lines.size() || lines[n] == "end")
      return errorAt(path, line_no(),
                     "the records end after " + std::to_string(r) + " of " +
                         std::to_string(record_count.value()) + " (line " +
                         std::to_string(records_line) + ")");
    const std::string_view line = lines[n];
    if (line.rfind("trial=", 0) != 0)
      return errorAt(path, line_no(), "a record must begin 'trial=INDEX'");
    const size_t tab = line.find('\t');
    const std::string_view index_text =
        line.substr(6, tab == std::string_view::npos ? std::string_view::npos : tab - 6);
    const auto index = parseCount(index_text);
    if (!index) return errorAt(path, line_no(), "trial: " + index.error());
    const auto trial = static_cast<size_t>(index.value());
    if (trial >= file.trials)
      return errorAt(path, line_no(),
                     "trial " + std::to_string(trial) + " is past the plan's " +
                         std::to_string(file.trials) + " trials");
    if (!inShard(trial, file.shard))
      return errorAt(
          path, line_no(),
          "trial " + std::to_string(trial) + " does not belong to shard " + shardName(file.shard));
    if (const auto it = seen.find(trial); it != seen.end())
      return errorAt(path, line_no(),
                     "trial " + std::to_string(trial) + " again (also line " +
                         std::to_string(it->second) + ")");
    seen[trial] = line_no();
    file.records.push_back(
        {trial,
         std::string(tab == std::string_view::npos ? std::string_view() : line.substr(tab + 1)),
         path, line_no()});
  }
  if (n >= lines.size() || lines[n] != "end")
    return errorAt(path, line_no(),
                   n < lines.size()
                       ? "'end' expected after " + std::to_string(record_count.value()) + " records"
                       : "the file ends before 'end': truncated?");
  if (!split.ends_with_newline && n + 1 == lines.size())
    return errorAt(path, line_no(), "no newline after 'end': truncated?");
  if (n + 1 < lines.size()) return errorAt(path, static_cast<int>(n + 2), "text after 'end'");
  for (size_t t = static_cast<size_t>(file.shard.index - 1); t < file.trials;
       t += static_cast<size_t>(file.shard.count)) {
    if (seen.count(t) == 0)
      return errorAt(
          path, records_line,
          "trial " + std::to_string(t) + " of shard " + shardName(file.shard) + " has no record");
  }
  return file;
}

base::Expected<MergedShards> mergeShards(const std::vector<ShardFile>& files) {
  if (files.empty()) return base::Error{"no shard files to merge"};
  const ShardFile& first = files.front();
  std::map<int, const ShardFile*> by_index;
  for (const ShardFile& f : files) {
    if (f.experiment != first.experiment)
      return errorAt(
          f.path, 2,
          "experiment " + f.experiment + ", but " + first.path + " is " + first.experiment);
    const size_t common = std::min(f.settings.size(), first.settings.size());
    for (size_t i = 0; i < common; ++i) {
      const ShardSetting& a = first.settings[i];
      const ShardSetting& b = f.settings[i];
      if (a.key != b.key || a.value != b.value)
        return errorAt(b.path, b.line,
                       "setting '" + b.key + " " + b.value + "' differs from " +
                           at(a.path, a.line) + "'" + a.key + " " + a.value +
                           "': these shards are of different runs");
    }
    if (f.settings.size() != first.settings.size()) {
      const ShardFile& longer = f.settings.size() > first.settings.size() ? f : first;
      const ShardSetting& extra = longer.settings[common];
      return errorAt(extra.path, extra.line,
                     "setting '" + extra.key + "' is not in " +
                         (&longer == &f ? first.path : f.path) +
                         ": these shards are of different runs");
    }
    if (f.shard.count != first.shard.count)
      return errorAt(f.path, f.shard_line,
                     "shard " + shardName(f.shard) + ", but " + at(first.path, first.shard_line) +
                         "shard " + shardName(first.shard) + ": a different number of shards");
    if (f.trials != first.trials)
      return errorAt(f.path, f.shard_line + 1,
                     std::to_string(f.trials) + " trials, but " + first.path + " has " +
                         std::to_string(first.trials));
    if (const auto it = by_index.find(f.shard.index); it != by_index.end())
      return errorAt(f.path, f.shard_line,
                     "shard " + shardName(f.shard) + " again (also " +
                         where(it->second->path, it->second->shard_line) + ")");
    by_index[f.shard.index] = &f;
  }
  for (int i = 1; i <= first.shard.count; ++i) {
    if (by_index.count(i) != 0) continue;
    std::string have;
    for (const auto& [index, f] : by_index)
      have += (have.empty() ? "" : ", ") + std::to_string(index) + " (" + f->path + ")";
    return base::Error{"shard " + std::to_string(i) + "/" + std::to_string(first.shard.count) +
                       " of " + first.experiment + " is missing; merging shards " + have};
  }
  MergedShards merged;
  merged.experiment = first.experiment;
  merged.settings = first.settings;
  merged.trials = first.trials;
  std::vector<const ShardRecord*> by_trial(first.trials, nullptr);
  for (const ShardFile& f : files) {
    for (const ShardRecord& r : f.records) {
      if (by_trial[r.trial] != nullptr)
        return errorAt(r.path, r.line,
                       "trial " + std::to_string(r.trial) + " also at " +
                           where(by_trial[r.trial]->path, by_trial[r.trial]->line));
      by_trial[r.trial] = &r;
    }
  }
  for (size_t t = 0; t < by_trial.size(); ++t) {
    if (by_trial[t] == nullptr)
      return base::Error{first.experiment + ": trial " + std::to_string(t) + " has no record"};
    merged.records.push_back(*by_trial[t]);
  }
  return merged;
}

base::Expected<std::vector<ShardFile>> readShardFiles(const std::vector<std::string>& paths) {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const std::string& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(p, ec)) {
        const std::string name = e.path().filename().string();
        if (name.find(".shard-") != std::string::npos && name.size() > 4 &&
            name.compare(name.size() - 4, 4, ".txt") == 0 && e.is_regular_file(ec))
          found.push_back(e.path().string());
      }
      if (ec) return base::Error{p + ": " + ec.message()};
      if (found.empty()) return base::Error{p + ": no shard files (NAME.shard-I-of-N.txt)"};
      std::sort(found.begin(), found.end());
      names.insert(names.end(), found.begin(), found.end());
    } else {
      names.push_back(p);
    }
  }
  std::vector<ShardFile> files;
  for (const std::string& name : names) {
    std::ifstream in(name, std::ios::binary);
    if (!in) return base::Error{name + ": cannot be read"};
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto file = parseShardFile(name, text);
    if (!file) return base::Error{file.error()};
    files.push_back(std::move(file).value());
  }
  return files;
}

base::Error SettingsReader::fail(const std::string& message) const {
  const std::string where =
      last_ != nullptr ? last_->path + ":" + std::to_string(last_->line) + ": " : "";
  return base::Error{where + message};
}

base::Expected<std::string> SettingsReader::take(const std::string& key) {
  if (next_ >= settings_.size()) return fail("setting '" + key + "' missing");
  last_ = &settings_[next_++];
  if (last_->key != key) return fail("setting '" + key + "' expected, found '" + last_->key + "'");
  return last_->value;
}

base::Expected<int> SettingsReader::trials() {
  const auto text = take("trials");
  if (!text) return base::Error{text.error()};
  const int trials = std::atoi(text.value().c_str());
  if (trials < 1 || std::to_string(trials) != text.value())
    return fail("trials: '" + text.value() + "' is not a positive integer");
  return trials;
}

base::Expected<std::vector<std::string>> SettingsReader::worldDigests(
    const std::vector<std::string>& worlds) {
  std::vector<std::string> digests;
  for (; next_ < settings_.size(); ++next_) {
    last_ = &settings_[next_];
    const std::string key =
        "world:" + (digests.size() < worlds.size() ? worlds[digests.size()] : std::string("?"));
    if (last_->key != key)
      return fail("setting '" + key + "' expected, found '" + last_->key + "'");
    digests.push_back(last_->value);
  }
  return digests;
}

}  // namespace autochroma::app
