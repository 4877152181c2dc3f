#include "state/state_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "state/model_file.hpp"
#include "state/params_file.hpp"
#include "state/state_loader.hpp"
#include "state/state_write.hpp"
#include "vision/color_map_file.hpp"
#include "vision/wire/model_messages.hpp"

namespace autochroma::state {
namespace {

namespace fs = std::filesystem;

ModelKind kindOf(const vision::ColorModel& model) {
  if (std::holds_alternative<vision::GaussianModel>(model)) return ModelKind::kGaussian;
  if (std::holds_alternative<vision::HistogramModel>(model)) return ModelKind::kHistogram;
  return ModelKind::kNone;
}

// --fresh: the journal, the models, the parameters and the map go; corrupt/
// (what a person may still want to look at) and the lock stay.
int removeState(const StateLayout& layout) {
  int removed = 0;
  std::error_code ec;
  for (const std::string& p : {layout.journal(), layout.params(), layout.colorMap()})
    removed += fs::remove(p, ec) ? 1 : 0;
  for (const fs::directory_entry& e : fs::directory_iterator(layout.modelsDir(), ec))
    removed += e.is_regular_file(ec) && fs::remove(e.path(), ec) ? 1 : 0;
  return removed;
}

void removeIfThere(const StateLayout& layout, const std::string& relative) {
  if (relative.empty()) return;
  std::error_code ec;
  fs::remove(layout.path(relative), ec);  // a leftover is swept at the next open
}

}  // namespace

base::Expected<std::unique_ptr<StateDirectory>> StateDirectory::open(const std::string& dir,
                                                                     const WorldIdentity& identity,
                                                                     bool fresh,
                                                                     RestoredState& restored) {
  if (const std::string problem = identityProblem(identity); !problem.empty())
    return base::Error{dir + ": cannot keep a state for this world: " + problem};
  StateLayout layout(dir);
  std::error_code ec;
  fs::create_directories(layout.modelsDir(), ec);
  if (ec) return base::Error{"cannot create " + layout.modelsDir() + ": " + ec.message()};
  if (::access(dir.c_str(), W_OK) != 0)
    return base::Error{"cannot write to " + dir + ": " + std::strerror(errno)};
  const int lock_fd = ::open(layout.lock().c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd < 0) return base::Error{"cannot open " + layout.lock() + ": " + std::strerror(errno)};
  if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(lock_fd);
    return base::Error{dir + " is in use by another autochroma (" + layout.lock() +
                       " is locked): " + std::strerror(error)};
  }
  std::unique_ptr<StateDirectory> state(new StateDirectory(layout, lock_fd));
  if (fresh) {
    const int removed = removeState(layout);
    restored.fresh = true;
    restored.notices.push_back("--fresh: removed the state in " + dir + " (" +
                               std::to_string(removed) + " files)");
  }
  if (auto loaded = StateLoader(*state, identity, restored).load(); !loaded)
    return base::Error{loaded.error()};
  restored.journal_entries = state->journal_.entries.size();
  return state;
}

StateDirectory::~StateDirectory() {
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

base::Status StateDirectory::commitValidated(int color, const vision::ColorModel& model,
                                             const learning::ColorRecord& record,
                                             const hal::Pose2D& pose, int64_t wall_unix_s) {
  const size_t c = static_cast<size_t>(color);
  if (color < 0 || c >= journal_.identity.colors.size() || !vision::isLearnt(model))
    return base::Error{"no colour " + std::to_string(color) + " with a model to save"};
  const std::string& name = journal_.identity.colors[c];
  vision::ColorModelFacts facts;
  facts.name = name;
  facts.p_value = record.p_value;
  facts.samples = record.samples;
  facts.valid = true;
  facts.attempts = record.attempts;
  facts.learnt_at_s = record.learnt_at_s;
  const ModelFileBytes file = serializeModelFile(model, facts);

  JournalEntry e;
  e.sequence = next_sequence_;
  e.kind = EntryKind::kValidated;
  e.color = static_cast<uint8_t>(c);
  e.model = kindOf(model);
  e.model_bytes = file.payload_bytes;
  e.model_crc = file.payload_crc;
  e.p_value = record.p_value;
  e.samples = record.samples;
  e.attempts = record.attempts;
  e.refinements = record.refinements;
  e.learnt_at_s = record.learnt_at_s;
  e.pose_x_m = pose.x_m;
  e.pose_y_m = pose.y_m;
  e.pose_theta_rad = pose.theta_rad;
  e.wall_unix_s = wall_unix_s;

  const std::string relative = StateLayout::modelFile(name, e.sequence);
  if (auto written = writeStateFile(layout_.path(relative), file.bytes); !written) return written;
  journal_.entries.push_back(e);
  if (auto committed = writeStateFile(layout_.journal(), serializeJournal(journal_)); !committed) {
    journal_.entries.pop_back();
    removeIfThere(layout_, relative);
    return committed;
  }
  ++next_sequence_;
  removeIfThere(layout_, model_files_[c]);
  model_files_[c] = relative;
  return base::Ok{};
}

base::Status StateDirectory::commitForgotten(int color, int64_t wall_unix_s) {
  const size_t c = static_cast<size_t>(color);
  if (color < 0 || c >= journal_.identity.colors.size())
    return base::Error{"no colour " + std::to_string(color) + " to forget"};
  JournalEntry e;
  e.sequence = next_sequence_;
  e.kind = EntryKind::kForgotten;
  e.color = static_cast<uint8_t>(c);
  e.wall_unix_s = wall_unix_s;
  journal_.entries.push_back(e);
  if (auto committed = writeStateFile(layout_.journal(), serializeJournal(journal_)); !committed) {
    journal_.entries.pop_back();
    return committed;
  }
  ++next_sequence_;
  removeIfThere(layout_, model_files_[c]);
  model_files_[c].clear();
  return base::Ok{};
}

base::Status StateDirectory::saveParams(const std::string& text) {
  if (has_saved_params_ && saved_params_ == text) return base::Ok{};
  if (auto written = writeStateFile(layout_.params(), serializeParamsFile(text)); !written)
    return written;
  saved_params_ = text;
  has_saved_params_ = true;
  return base::Ok{};
}

base::Status StateDirectory::saveColorMap(const vision::ColorMap& map) {
  std::vector<uint8_t> bytes;
  try {
    bytes = vision::serializeColorMap(map);
  } catch (const std::invalid_argument& e) {
    return base::Error{layout_.colorMap() + ": " + e.what()};
  }
  return writeStateFile(layout_.colorMap(), bytes);
}

std::string StateDirectory::setAside(const std::string& relative, const std::string& why) {
  auto moved = state::setAside(layout_, relative);
  if (!moved) return why + "; not used, and could not be set aside: " + moved.error();
  return why + "; set aside as " + moved.value();
}

}  // namespace autochroma::state
