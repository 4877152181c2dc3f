#include "app/sim/freespace_report.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "app/json_writer.hpp"
#include "base/atomic_file.hpp"
#include "freespace/colour_constancy.hpp"
#include "freespace/model_selection.hpp"

namespace autochroma::app {
namespace {

void scores(JsonWriter& j, const char* key, const freespace::Confusion& c) {
  j.key(key).beginObject();
  j.field("precision", c.precision()).field("recall", c.recall()).field("f", c.f());
  j.field("tp", static_cast<size_t>(c.tp)).field("fp", static_cast<size_t>(c.fp));
  j.field("fn", static_cast<size_t>(c.fn)).field("tn", static_cast<size_t>(c.tn));
  j.endObject();
}

std::string row(const char* what, const freespace::Confusion& c) {
  char line[160];
  std::snprintf(line, sizeof line, "| %s | %.3f | %.3f | %.3f | %llu |\n", what, c.precision(),
                c.recall(), c.f(), static_cast<unsigned long long>(c.total()));
  return line;
}

const char* nName(freespace::ClassifierKind kind) {
  return kind == freespace::ClassifierKind::kHistogram ? "bins_per_channel" : "components";
}

// What cross-validation chose and what it asked to choose.
void selectionJson(JsonWriter& j, const freespace::ModelSelection& sel,
                   const freespace::TrainerSettings& asked) {
  using freespace::ClassifierKind;
  j.key("selection").beginObject();
  j.key("chosen").beginObject();
  j.field("classifier", asked.choose_kind).field("space", asked.choose_space);
  j.field("bins_per_channel",
          (asked.choose_kind || asked.kind == ClassifierKind::kHistogram) && asked.bins == 0);
  j.field("components",
          (asked.choose_kind || asked.kind == ClassifierKind::kGmm) && asked.components == 0);
  j.field("theta", asked.theta == 0.0);
  j.endObject();
  j.field("method", "cross-validation, folds contiguous along the route");
  j.field("folds", sel.folds).field("fits", sel.fits).field("cpu_s", sel.cpu_s);
  j.field("cv_f_mean", sel.chosen.f_mean).field("cv_f_se", sel.chosen.f_se);
  j.key("rows").beginArray();
  for (const freespace::SelectionRow& r : sel.rows) {
    j.beginObject();
    j.field("classifier", freespace::name(r.kind));
    j.field("space", std::string(freespace::name(r.space)));
    j.field(nName(r.kind), r.n).field("theta", r.theta);
    j.field("cv_f_mean", r.f_mean).field("cv_f_se", r.f_se).field("parameters", r.parameters);
    j.endObject();
  }
  j.endArray();
  j.endObject();
}

// The best row of each classifier and space, for people.
std::string selectionMarkdown(const freespace::ModelSelection& sel,
                              const freespace::TrainerSettings& asked) {
  using freespace::ClassifierKind;
  std::vector<std::string> what;
  if (asked.choose_kind) what.emplace_back("classifier");
  if (asked.choose_space) what.emplace_back("colour space");
  if ((asked.choose_kind || asked.kind == ClassifierKind::kHistogram) && asked.bins == 0)
    what.emplace_back("bins");
  if ((asked.choose_kind || asked.kind == ClassifierKind::kGmm) && asked.components == 0)
    what.emplace_back("components");
  if (asked.theta == 0.0) what.emplace_back("theta");
  std::string list;
  for (size_t i = 0; i < what.size(); ++i)
    list += (i == 0 ? "" : i + 1 == what.size() ? " and " : ", ") + what[i];
  char line[400];
  std::snprintf(line, sizeof line,
                "Chosen by %d-fold cross-validation over the training views, each fold a stretch "
                "of the route (%s): mean F %.3f ± %.3f (standard error) on the views held out; "
                "%zu fits in %.1f s of CPU.\n\n",
                sel.folds, list.c_str(), sel.chosen.f_mean, sel.chosen.f_se, sel.fits, sel.cpu_s);
  std::string md = line;
  md += "| classifier | space | best n | best theta | cross-validated F |\n|---|---|---|---|---|\n";
  std::vector<const freespace::SelectionRow*> best;
  for (const freespace::SelectionRow& r : sel.rows) {
    auto same = std::find_if(best.begin(), best.end(), [&](const freespace::SelectionRow* b) {
      return b->kind == r.kind && b->space == r.space;
    });
    if (same == best.end())
      best.push_back(&r);
    else if (r.f_mean > (*same)->f_mean)
      *same = &r;
  }
  for (const freespace::SelectionRow* r : best) {
    const bool chosen = r->kind == sel.chosen.kind && r->space == sel.chosen.space;
    std::snprintf(line, sizeof line, "| %s%s%s | %s | %d%s | %.3g | %.3f ± %.3f |\n",
                  chosen ? "**" : "", freespace::name(r->kind), chosen ? "**" : "",
                  std::string(freespace::name(r->space)).c_str(), r->n,
                  r->kind != ClassifierKind::kHistogram     ? ""
                  : freespace::histogramDims(r->space) == 3 ? "³"
                                                            : "²",
                  r->theta, r->f_mean, r->f_se);
    md += line;
  }
  return md + "\n";
}

base::Status write(const std::string& path, const std::string& text) {
  return base::writeFileAtomically(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

std::string freeSpaceReportJson(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                bool camera_only) {
  const freespace::FreeSpaceClassifier& c = run.classifier;
  const freespace::TrainerSettings& s = c.trained() ? c.settings() : options.trainer;
  JsonWriter j;
  j.beginObject();
  j.field("world", run.world).field("seed", static_cast<size_t>(options.seed));
  j.field("camera_only", camera_only);
  j.field("final_state", run.final_state).field("ok", run.ok).field("error", run.error);
  j.field("sim_time_s", run.sim_time_s).field("wall_time_s", run.wall_time_s);
  j.field("travelled_m", run.travelled_m).field("stalled_s", run.stalled_s);
  j.field("attempts", run.attempts);
  j.key("views").beginObject();
  j.field("train", run.train.size()).field("held_out", run.held_out.size());
  j.field("test", run.test.size());
  j.field("metres_per_px", run.bird_eye_metres_per_px);
  j.endObject();
  j.key("model").beginObject();
  j.field("classifier", freespace::name(s.kind));
  j.field("space", freespace::spaceChoiceName({s.constancy, s.space}));
  if (s.kind == freespace::ClassifierKind::kHistogram)
    j.field("bins_per_channel", s.bins);
  else
    j.field("components", c.components());
  j.field("theta", c.theta());
  j.field("obstacle_model", s.obstacle_model);
  j.field("parameters", c.parameterCount()).field("training_pixels", c.trainingPixels());
  j.field("storage_bytes", c.trained() ? c.toMessage().ByteSizeLong() : size_t{0});
  if (c.selection() != nullptr) selectionJson(j, *c.selection(), options.trainer);
  j.endObject();
  scores(j, "test_vs_laser", run.test_scores.laser);
  scores(j, "test_vs_truth", run.test_scores.truth);
  scores(j, "laser_labels_vs_truth", run.label_quality.truth);
  if (run.label_quality_dead_reckoning.truth.total() > 0)
    scores(j, "dead_reckoning_labels_vs_truth", run.label_quality_dead_reckoning.truth);
  j.key("scan_matches").beginObject();
  j.field("enabled", options.scan_matching).field("matched", run.scan_matches.matched);
  j.field("partial", run.scan_matches.partial).field("refused", run.scan_matches.refused);
  j.endObject();
  const auto pose = [&j](const char* name, const free_space::PoseErrors& e) {
    if (e.views == 0) return;
    j.key(name).beginObject();
    j.field("views", e.views).field("mean_m", e.mean_m).field("max_m", e.max_m);
    j.field("max_heading_deg", e.max_heading_rad * 180 / std::numbers::pi);
    j.field("window_scans", e.window_scans).field("window_mean_m", e.window_mean_m);
    j.field("window_max_m", e.window_max_m);
    j.field("window_max_heading_deg", e.window_max_heading_rad * 180 / std::numbers::pi);
    j.endObject();
  };
  pose("pose_error", run.pose_error);
  pose("pose_error_dead_reckoning", run.pose_error_dead_reckoning);
  j.key("transitions").beginArray();
  for (const std::string& t : run.transitions)
    j.value(t);
  j.endArray();
  j.endObject();
  return j.str() + "\n";
}

std::string freeSpaceReportMarkdown(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                    bool camera_only) {
  const freespace::FreeSpaceClassifier& c = run.classifier;
  const freespace::TrainerSettings& s = c.trained() ? c.settings() : options.trainer;
  std::string md = "# Free space: " + run.world + "\n\n";
  char line[400];
  std::snprintf(line, sizeof line,
                "%s, seed %llu: **%s** after %.1f s simulated (%.1f s wall), %.1f m driven, "
                "%d attempt(s). %zu training views, %zu test views.%s\n\n",
                camera_only ? "Camera-only robot with a loaded model" : "Learnt on the spot",
                static_cast<unsigned long long>(options.seed), run.final_state.c_str(),
                run.sim_time_s, run.wall_time_s, run.travelled_m, run.attempts,
                run.train.size() + run.held_out.size(), run.test.size(),
                run.error.empty() ? "" : (" " + run.error + ".").c_str());
  md += line;
  std::snprintf(line, sizeof line,
                "Model: %s in %s, %s %d, theta %.3g, %zu parameters, %zu training pixels%s.\n\n",
                freespace::name(s.kind), freespace::spaceChoiceName({s.constancy, s.space}).c_str(),
                s.kind == freespace::ClassifierKind::kHistogram ? "bins" : "components",
                s.kind == freespace::ClassifierKind::kHistogram ? s.bins : c.components(),
                c.theta(), c.parameterCount(), c.trainingPixels(),
                s.obstacle_model ? ", with an obstacle model" : "");
  md += line;
  if (c.selection() != nullptr) md += selectionMarkdown(*c.selection(), options.trainer);
  md += "| measured | precision | recall | F | pixels |\n|---|---|---|---|---|\n";
  md += row("model vs laser labels (test views)", run.test_scores.laser);
  md += row("model vs ground truth (test views)", run.test_scores.truth);
  md += row("laser labels vs ground truth (all views)", run.label_quality.truth);
  md +=
      "\n`views.png`: test views, each bird-eye | laser labels (white free, black obstacle, "
      "grey unknown, yellow robot) | classified (green free, red obstacle) | ground truth.\n";
  return md;
}

base::Status writeFreeSpaceReport(const FreeSpaceRun& run, const FreeSpaceRunOptions& options,
                                  bool camera_only, const std::string& dir) {
  if (auto s = write(dir + "/report.json", freeSpaceReportJson(run, options, camera_only)); !s)
    return s;
  return write(dir + "/report.md", freeSpaceReportMarkdown(run, options, camera_only));
}

}  // namespace autochroma::app
