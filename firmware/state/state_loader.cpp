#include "state/state_loader.hpp"

#include <ctime>
#include <filesystem>
#include <span>
#include <stdexcept>

#include "base/atomic_file.hpp"
#include "state/byte_codec.hpp"
#include "state/model_file.hpp"
#include "state/params_file.hpp"
#include "state/state_write.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma::state {
namespace {

namespace fs = std::filesystem;

constexpr size_t kDamageLinesShown = 3;

std::span<const uint8_t> asBytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

}  // namespace

base::Status StateLoader::load() {
  removeTemporaries();
  if (auto journal = loadJournal(); !journal) return journal;
  loadModels();
  sweepModelFiles();
  loadParams();
  checkColorMap();
  if (journal_damaged_ || !untrusted_colors_.empty()) return rewriteJournal();
  return base::Ok{};
}

void StateLoader::removeTemporaries() {
  int removed = 0;
  for (const std::string& dir : {dir_.layout().dir(), dir_.layout().modelsDir()}) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      if (!e.is_regular_file(ec) || !isTemporaryFile(e.path().filename().string())) continue;
      if (fs::remove(e.path(), ec)) ++removed;
    }
  }
  if (removed > 0)
    notice("removed " + std::to_string(removed) +
           " unfinished temporary file(s): a save cut short, never used");
}

base::Status StateLoader::loadJournal() {
  const std::string path = dir_.layout().journal();
  dir_.journal_ = Journal{identity_, {}};
  if (!exists(path)) return base::Ok{};
  const auto read = base::readFile(path);
  if (!read) return base::Error{read.error()};
  auto parsed = parseJournal(asBytes(read.value()), path);
  if (!parsed) {
    journal_untrusted_ = true;
    notice(dir_.setAside("journal.bin", parsed.error()));
    return base::Ok{};
  }
  const Journal& found = parsed.value().journal;
  if (!(found.identity == identity_))
    return base::Error{path + ": this state is of " + describe(found.identity) +
                       ", and this run is of " + describe(identity_) +
                       ": pass --fresh to start over in " + dir_.layout().dir() +
                       ", or --state-dir for another directory"};
  dir_.journal_ = found;
  const std::vector<std::string>& damage = parsed.value().damage;
  if (!damage.empty()) {
    journal_damaged_ = true;
    for (size_t i = 0; i < damage.size() && i < kDamageLinesShown; ++i)
      notice(damage[i]);
    if (damage.size() > kDamageLinesShown)
      notice(path + ": and " + std::to_string(damage.size() - kDamageLinesShown) +
             " more damaged entries");
    notice(dir_.setAside(
        "journal.bin", path + ": " + std::to_string(found.entries.size()) + " sound entries kept"));
  }
  if (!found.entries.empty()) dir_.next_sequence_ = found.entries.back().sequence + 1;
  return base::Ok{};
}

void StateLoader::loadModels() {
  const Journal& journal = dir_.journal_;
  const size_t colors = identity_.colors.size();
  dir_.model_files_.assign(colors, "");
  std::vector<const JournalEntry*> newest(colors, nullptr);
  for (const JournalEntry& e : journal.entries) {
    newest[e.color] = &e;
    if (e.kind == EntryKind::kValidated)
      out_.plan_from = hal::Pose2D{e.pose_x_m, e.pose_y_m, e.pose_theta_rad};
  }
  for (size_t c = 0; c < colors; ++c) {
    const JournalEntry* e = newest[c];
    if (e == nullptr || e->kind != EntryKind::kValidated) continue;
    const std::string& name = identity_.colors[c];
    const std::string relative = StateLayout::modelFile(name, e->sequence);
    const std::string path = dir_.layout().path(relative);
    const std::string relearnt = ": colour " + name + " will be learnt again";
    untrusted_colors_.push_back(static_cast<int>(c));  // until shown sound
    if (!exists(path)) {
      notice(path + ": missing, though journal entry " + std::to_string(e->sequence) + " names it" +
             relearnt);
      continue;
    }
    const auto read = base::readFile(path);
    if (!read) {
      notice(read.error() + relearnt);
      continue;
    }
    auto model = parseModelFile(asBytes(read.value()), path);
    if (!model) {
      notice(dir_.setAside(relative, model.error() + relearnt));
      continue;
    }
    const ModelFile& m = model.value();
    if (m.name != name || m.payload_bytes != e->model_bytes || m.payload_crc != e->model_crc) {
      notice(dir_.setAside(relative, path + ": byte 16: holds '" + m.name + "', " +
                                         std::to_string(m.payload_bytes) + " bytes, CRC-32 " +
                                         hex32(m.payload_crc) + "; journal entry " +
                                         std::to_string(e->sequence) + " validated '" + name +
                                         "', " + std::to_string(e->model_bytes) + " bytes, " +
                                         hex32(e->model_crc) + relearnt));
      continue;
    }
    untrusted_colors_.pop_back();
    learning::RestoredColor r;
    r.color = static_cast<int>(c);
    r.model = m.model;
    r.record.p_value = e->p_value;
    r.record.samples = e->samples;
    r.record.attempts = e->attempts;
    r.record.refinements = e->refinements;
    r.record.learnt_at_s = e->learnt_at_s;
    out_.colors.push_back(std::move(r));
    dir_.model_files_[c] = relative;
  }
}

void StateLoader::sweepModelFiles() {
  int removed = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_.layout().modelsDir(), ec)) {
    const std::string file = e.path().filename().string();
    const std::string relative = "models/" + file;
    if (!e.is_regular_file(ec) || !modelFileSequence(file)) continue;  // not ours
    bool named = false;
    for (const std::string& m : dir_.model_files_)
      named = named || m == relative;
    if (named) continue;
    if (journal_untrusted_ || journal_damaged_) {
      // It may be what a damaged entry named: kept for a person to look at.
      notice(dir_.setAside(relative, e.path().string() + ": no sound journal entry names it"));
    } else if (fs::remove(e.path(), ec)) {
      ++removed;
    }
  }
  if (removed > 0)
    notice("removed " + std::to_string(removed) +
           " model file(s) no journal entry names: saved by a save a kill cut short, or "
           "replaced by a later one");
}

void StateLoader::loadParams() {
  const std::string path = dir_.layout().params();
  if (!exists(path)) return;
  const auto read = base::readFile(path);
  if (!read) {
    notice(read.error() + ": parameters not restored");
    return;
  }
  auto text = parseParamsFile(asBytes(read.value()), path);
  if (!text) {
    notice(dir_.setAside("params.bin", text.error() + ": parameters not restored"));
    return;
  }
  out_.params_text = text.value();
  dir_.saved_params_ = text.value();
  dir_.has_saved_params_ = true;
}

void StateLoader::checkColorMap() {
  // Never used to restore (the map is rebuilt from the models), but a file
  // that is not sound is not left for `segment --map` to trip on.
  const std::string path = dir_.layout().colorMap();
  if (!exists(path)) return;
  const auto read = base::readFile(path);
  if (!read) return;
  auto map = vision::parseColorMap(asBytes(read.value()), path);
  if (!map) {
    notice(
        dir_.setAside("colormap.bin", map.error() + ": rebuilt from the models at the next save"));
  } else if (map.value().colorNames() != identity_.colors) {
    notice(dir_.setAside("colormap.bin",
                         path + ": byte 14: its colours are not the world's: rebuilt at the "
                                "next save"));
  }
}

base::Status StateLoader::rewriteJournal() {
  Journal& journal = dir_.journal_;
  for (const int c : untrusted_colors_) {
    JournalEntry e;
    e.sequence = dir_.next_sequence_++;
    e.kind = EntryKind::kForgotten;
    e.color = static_cast<uint8_t>(c);
    e.wall_unix_s = static_cast<int64_t>(std::time(nullptr));
    journal.entries.push_back(e);
  }
  const auto bytes = serializeJournal(journal);
  if (auto written = writeStateFile(dir_.layout().journal(), bytes); !written)
    return base::Error{"cannot rewrite the journal from its sound entries: " + written.error()};
  return base::Ok{};
}

}  // namespace autochroma::state
