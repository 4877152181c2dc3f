#include "app/state_keeper.hpp"

#include <cstdio>
#include <ctime>
#include <utility>

#include "app/robot_params.hpp"
#include "telemetry/param_file.hpp"
#include "vision/color_map.hpp"

namespace autochroma::app {
namespace {

int64_t wallNowS() {
  return static_cast<int64_t>(std::time(nullptr));
}

}  // namespace

base::Expected<std::unique_ptr<StateKeeper>> StateKeeper::open(const std::string& dir,
                                                               const state::WorldIdentity& identity,
                                                               bool fresh, LineSink sink) {
  state::RestoredState restored;
  auto opened = state::StateDirectory::open(dir, identity, fresh, restored);
  if (!opened) return base::Error{opened.error()};
  std::unique_ptr<StateKeeper> keeper(
      new StateKeeper(std::move(opened).value(), std::move(restored), std::move(sink)));
  for (const std::string& notice : keeper->restored_.notices)
    keeper->report("state: " + notice);
  return keeper;
}

StateKeeper::StateKeeper(std::unique_ptr<state::StateDirectory> dir, state::RestoredState restored,
                         LineSink sink)
    : dir_(std::move(dir)), restored_(std::move(restored)), sink_(std::move(sink)) {
  saved_.resize(dir_->journal().identity.colors.size());
  for (const learning::RestoredColor& r : restored_.colors)
    saved_[static_cast<size_t>(r.color)] = Saved{true, r.model.index(), r.record};
}

std::string StateKeeper::banner() const {
  const std::string& dir = dir_->layout().dir();
  const std::vector<std::string>& colors = dir_->journal().identity.colors;
  if (restored_.colors.empty()) {
    if (restored_.fresh) return "state: starting over in " + dir + " (--fresh)";
    if (restored_.journal_entries == 0) return "state: new state in " + dir;
    return "state: nothing to resume in " + dir + " (journal " +
           std::to_string(restored_.journal_entries) + " entries, no colour known)";
  }
  std::string names;
  for (const learning::RestoredColor& r : restored_.colors)
    names += (names.empty() ? "" : ", ") + colors[static_cast<size_t>(r.color)];
  return "state: resumed " + std::to_string(restored_.colors.size()) + "/" +
         std::to_string(colors.size()) + " colours from " + dir + " (journal " +
         std::to_string(restored_.journal_entries) + " entries): " + names;
}

void StateKeeper::configure(color_learning::ColorLearningParams& params,
                            planning::PlannerWeights& weights) {
  RobotTunables tunables{params, weights, {}};
  telemetry::ParamTable table = robotParamTable(tunables);
  // Only a resumed run takes the saved parameters, so that it goes on as the
  // colours it resumes were learnt; a run with nothing to resume uses its own.
  if (restored_.params_text && !restored_.colors.empty()) {
    const std::string source = dir_->layout().params();
    if (auto applied = telemetry::applyParamText(table, *restored_.params_text, source); applied) {
      applyTunables(tunables, params, weights);
      report("state: parameters restored from " + source);
    } else {
      // Sound on disk, but not for this firmware's table (a parameter since
      // renamed, say): the run's own are used and saved over it.
      // applyParamText changes nothing unless every line is good.
      report("state: " + dir_->setAside("params.bin", applied.error() + ": not used"));
    }
  }
  params_text_ = telemetry::formatParamFile(table);
}

void StateKeeper::onRunStart(const RunScope& scope) {
  scope_.emplace(scope);
  if (params_text_.empty()) {
    // configure() was not called (a hook list without it): the defaults.
    RobotTunables tunables;
    params_text_ = telemetry::formatParamFile(robotParamTable(tunables));
  }
  params_pending_ = true;
  // The map the run starts from is built from the restored models alone:
  // colormap.bin is brought up to it, whatever an earlier kill left.
  map_stale_ = !restored_.colors.empty();
  sync();
}

void StateKeeper::sync() {
  if (!scope_) return;
  if (retry_in_steps_ > 0) {
    --retry_in_steps_;
    return;
  }
  error_.clear();
  if (params_pending_) {
    const auto saved = dir_->saveParams(params_text_);
    params_pending_ = !saved;
    if (!saved) failed(saved.error());
  }
  const learning::ColorLedger& ledger = scope_->context.ledger();
  const std::vector<std::string>& names = scope_->world.colors;
  bool committed = false;
  for (size_t c = 0; c < saved_.size() && c < names.size(); ++c) {
    const int color = static_cast<int>(c);
    const auto validated = ledger.validated(color);
    Saved& saved = saved_[c];
    if (validated) {
      if (saved.known && saved.kind == validated->model.index() &&
          saved.record == validated->record)
        continue;
      if (auto ok = dir_->commitValidated(color, validated->model, validated->record,
                                          scope_->context.pose(), wallNowS());
          !ok) {
        failed("cannot save " + names[c] + ": " + ok.error());
        continue;
      }
      saved = Saved{true, validated->model.index(), validated->record};
      report("state: saved " + names[c] + " (" + std::string(vision::kindName(validated->model)) +
             ", journal " + std::to_string(dir_->journal().entries.size()) + " entries)");
      committed = true;
    } else if (saved.known) {
      if (auto ok = dir_->commitForgotten(color, wallNowS()); !ok) {
        failed("cannot save that " + names[c] + " is relearnt: " + ok.error());
        continue;
      }
      saved = Saved{};
      report("state: forgot " + names[c] + " (to be relearnt; journal " +
             std::to_string(dir_->journal().entries.size()) + " entries)");
      committed = true;
    }
  }
  if (committed || map_stale_) saveColorMap();
}

void StateKeeper::saveColorMap() {
  // From the validated models, not the run's map: that one may hold a model
  // that has not passed Valid() yet (between UpdateColorMap and Valid()).
  const learning::ColorLedger& ledger = scope_->context.ledger();
  std::vector<vision::ColorModel> models(ledger.size());
  for (size_t c = 0; c < models.size(); ++c)
    if (const auto v = ledger.validated(static_cast<int>(c))) models[c] = v->model;
  vision::ColorMap map(scope_->map.quantizer(), scope_->map.colorNames(), scope_->map.space());
  map.update(models, scope_->map.params());
  const auto saved = dir_->saveColorMap(map);
  map_stale_ = !saved;
  if (!saved) failed(saved.error());
}

void StateKeeper::onRunEnd(const RunResult& /*result*/) {
  retry_in_steps_ = 0;
  sync();
  scope_.reset();
}

void StateKeeper::report(const std::string& line) const {
  if (sink_) sink_(line);
}

void StateKeeper::failed(const std::string& what) {
  if (what != last_reported_) report("state: " + what);
  last_reported_ = what;
  if (error_.empty()) error_ = what;
  retry_in_steps_ = kRetrySteps;
}

}  // namespace autochroma::app
