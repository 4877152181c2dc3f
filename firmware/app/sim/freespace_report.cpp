#include "app/sim/freespace_report.hpp"

#include <cstdio>

#include "app/json_writer.hpp"
#include "base/atomic_file.hpp"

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
  j.field("space", std::string(freespace::name(s.space)));
  if (s.kind == freespace::ClassifierKind::kHistogram)
    j.field("bins_per_channel", s.bins);
  else
    j.field("components", c.components())
        .field("components_by_bic", options.trainer.components == 0);
  j.field("theta", c.theta()).field("theta_chosen_on_held_out", options.trainer.theta == 0.0);
  j.field("obstacle_model", s.obstacle_model);
  j.field("parameters", c.parameterCount()).field("training_pixels", c.trainingPixels());
  j.field("storage_bytes", c.trained() ? c.toMessage().ByteSizeLong() : size_t{0});
  j.endObject();
  scores(j, "test_vs_laser", run.test_scores.laser);
  scores(j, "test_vs_truth", run.test_scores.truth);
  scores(j, "laser_labels_vs_truth", run.label_quality.truth);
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
                "%d attempt(s). %zu training views (+%zu held out), %zu test views.%s\n\n",
                camera_only ? "Camera-only robot with a loaded model" : "Learnt on the spot",
                static_cast<unsigned long long>(options.seed), run.final_state.c_str(),
                run.sim_time_s, run.wall_time_s, run.travelled_m, run.attempts, run.train.size(),
                run.held_out.size(), run.test.size(),
                run.error.empty() ? "" : (" " + run.error + ".").c_str());
  md += line;
  std::snprintf(line, sizeof line,
                "Model: %s in %s, %s %d, theta %.3g%s, %zu parameters, %zu training pixels%s.\n\n",
                freespace::name(s.kind), std::string(freespace::name(s.space)).c_str(),
                s.kind == freespace::ClassifierKind::kHistogram ? "bins" : "components",
                s.kind == freespace::ClassifierKind::kHistogram ? s.bins : c.components(),
                c.theta(), options.trainer.theta == 0.0 ? " (chosen on held-out views)" : "",
                c.parameterCount(), c.trainingPixels(),
                s.obstacle_model ? ", with an obstacle model" : "");
  md += line;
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
