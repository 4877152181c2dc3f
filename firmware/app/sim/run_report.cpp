#include "app/sim/run_report.hpp"

#include <cstdio>
#include <span>

#include "app/json_writer.hpp"
#include "app/run_output.hpp"
#include "base/atomic_file.hpp"

namespace autochroma::app {
namespace {

void localizationJson(JsonWriter& json, const LocalizationSummary& s) {
  json.beginObject()
      .field("ran", s.ran)
      .field("x_cm", s.x_cm)
      .field("y_cm", s.y_cm)
      .field("theta_deg", s.theta_deg)
      .field("observations_per_frame", s.observations_per_frame);
  json.key("points").beginArray();
  for (const PointError& p : s.points) {
    json.beginObject()
        .field("target_x_m", p.target.x_m)
        .field("target_y_m", p.target.y_m)
        .field("x_cm", p.x_cm)
        .field("y_cm", p.y_cm)
        .field("theta_deg", p.theta_deg)
        .field("arrived", p.arrived)
        .endObject();
  }
  json.endArray().endObject();
}

}  // namespace

std::string fmt(const char* format, double a, double b, double c, double d) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d);
  return buf;
}

size_t totalStorage(const RunResult& run) {
  size_t total = 0;
  for (const ColorOutcome& c : run.colors)
    total += c.storage_bytes;
  return total;
}

std::string reportJson(const RunReport& r) {
  JsonWriter json;
  json.beginObject()
      .field("world", r.world)
      .field("model", r.model)
      .field("seed", static_cast<long long>(r.seed))
      .field("finished", r.run->finished)
      .field("sim_time_s", r.run->sim_time_s)
      .field("wall_time_s", r.wall_time_s)
      .field("learning_wall_time_s", r.run->wall_time_s)
      .field("frames", static_cast<long long>(r.run->frames))
      .field("accuracy", r.accuracy.accuracy)
      .field("accuracy_view_mean", r.accuracy.mean)
      .field("accuracy_view_sd", r.accuracy.sd)
      .field("test_views", r.accuracy.per_view.size())
      .field("scored_pixels", static_cast<long long>(r.accuracy.scored))
      .field("storage_bytes", totalStorage(*r.run))
      .field("planning_success", r.planning_success);
  firmwareJsonFields(json, *r.run);
  // peak_rss_kib is the learning run's, with the simulator in the process;
  // this is the whole process's, the judging (ground-truth maps, test views,
  // the localisation walk: simulator only) included.
  json.field("process_peak_rss_kib", static_cast<long long>(peakRssKib()));
  json.key("localization_colors").beginArray();
  for (const std::string& c : r.localization_colors)
    json.value(c);
  json.endArray();
  json.key("colors").beginArray();
  for (const ColorOutcome& c : r.run->colors) {
    json.beginObject();
    colorJsonFields(json, c);
    // How the test views' pixels of this colour were labelled.
    const auto ci = static_cast<int>(&c - r.run->colors.data());
    if (static_cast<size_t>(ci) < r.accuracy.confusion.size()) {
      json.field("test_pixels", static_cast<long long>(r.accuracy.truthPixels(ci)))
          .field("recall", r.accuracy.recall(ci));
      json.key("labelled_as").beginObject();
      const std::vector<int64_t>& row = r.accuracy.confusion[static_cast<size_t>(ci)];
      for (size_t l = 0; l < row.size(); ++l) {
        if (row[l] == 0) continue;
        json.field(l < r.run->colors.size() ? r.run->colors[l].name : "unlabelled",
                   static_cast<long long>(row[l]));
      }
      json.endObject();
    }
    json.endObject();
  }
  json.endArray();
  json.key("localization_error");
  localizationJson(json, r.localization);
  json.key("ground_truth_map").beginObject();
  json.field("accuracy", r.baseline_accuracy.accuracy)
      .field("accuracy_view_mean", r.baseline_accuracy.mean)
      .field("accuracy_view_sd", r.baseline_accuracy.sd)
      .field("storage_bytes", r.baseline_storage_bytes);
  json.key("localization_error");
  localizationJson(json, r.baseline_localization);
  json.endObject();
  json.endObject();
  return json.str() + "\n";
}

namespace {

std::string recallCell(const AccuracyResult& a, size_t color) {
  if (color >= a.confusion.size() || a.truthPixels(static_cast<int>(color)) == 0) return "–";
  return fmt("%.1f %%", 100 * a.recall(static_cast<int>(color)));
}

// The wrong label (or "unlabelled") most of the colour's test pixels got.
std::string mistakenFor(const AccuracyResult& a, size_t color,
                        const std::vector<ColorOutcome>& colors) {
  if (color >= a.confusion.size()) return "–";
  const std::vector<int64_t>& row = a.confusion[color];
  size_t worst = color;
  for (size_t l = 0; l < row.size(); ++l) {
    if (l != color && (worst == color || row[l] > row[worst])) worst = l;
  }
  const int64_t n = a.truthPixels(static_cast<int>(color));
  if (worst == color || n == 0 || row[worst] == 0) return "–";
  const std::string name = worst < colors.size() ? colors[worst].name : "unlabelled";
  return name + fmt(" (%.1f %%)", 100.0 * static_cast<double>(row[worst]) / static_cast<double>(n));
}

}  // namespace

std::string reportMarkdown(const RunReport& r) {
  std::string md = "# autochroma run: " + r.world + "\n\n";
  md += "Model `" + r.model + "`, seed " + std::to_string(r.seed) + ". ";
  md += r.run->finished ? "Algorithm 1 finished" : "Algorithm 1 did **not** finish";
  md += fmt(" after %.1f s of robot time (%.1f s of wall time for learning, %.1f s in all).\n\n",
            r.run->sim_time_s, r.run->wall_time_s, r.wall_time_s);
  md += "| | learnt map | ground-truth map |\n|---|---|---|\n";
  md += fmt("| accuracy (pixels below the horizon) | %.2f %% | %.2f %% |\n",
            100 * r.accuracy.accuracy, 100 * r.baseline_accuracy.accuracy);
  md += fmt("| per view, mean ± sd | %.2f ± %.2f %% | %.2f ± %.2f %% |\n", 100 * r.accuracy.mean,
            100 * r.accuracy.sd, 100 * r.baseline_accuracy.mean, 100 * r.baseline_accuracy.sd);
  md += fmt("| storage | %.0f B | %.0f B |\n", static_cast<double>(totalStorage(*r.run)),
            static_cast<double>(r.baseline_storage_bytes));
  if (r.localization.ran) {
    md += fmt("| localisation error x, y | %.1f, %.1f cm |", r.localization.x_cm,
              r.localization.y_cm);
    md += fmt(" %.1f, %.1f cm |\n", r.baseline_localization.x_cm, r.baseline_localization.y_cm);
    md += fmt("| localisation error θ | %.1f ° | %.1f ° |\n", r.localization.theta_deg,
              r.baseline_localization.theta_deg);
  }
  md += "\nPlanning: " + std::string(r.planning_success ? "**success**" : "**failure**") +
        " (every colour localisation needs learnt:";
  for (const std::string& c : r.localization_colors)
    md += " " + c;
  md += ").\n\n";
  md +=
      "| colour | model | p-value | samples | attempts | bytes | valid | learnt at | recall | "
      "mostly mistaken for |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.run->colors.size(); ++i) {
    const ColorOutcome& c = r.run->colors[i];
    md += "| " + c.name + " | " + c.model + " | " +
          (c.p_value < 0 ? std::string("–") : fmt("%.3f", c.p_value)) + " | " +
          std::to_string(c.samples) + " | " + std::to_string(c.attempts) + " | " +
          std::to_string(c.storage_bytes) + " | " + (c.valid ? "yes" : "no") + " | " +
          (c.learnt_at_s < 0 ? std::string("–") : fmt("%.1f s", c.learnt_at_s)) + " | " +
          recallCell(r.accuracy, i) + " | " + mistakenFor(r.accuracy, i, r.run->colors) + " |\n";
  }
  md +=
      "\nAccuracy counts the test views' pixels that show a labelled object below the "
      "horizon height, as in seed 000; the ground-truth map is built from the simulator's "
      "labels over other views (the paper's hand-labelled map).\n\n";
  md += "![test views: original and segmented](segmented.png)\n\n";
  md += "![colour map slices](colormap-slices.png)\n";
  return md;
}

}  // namespace autochroma::app
