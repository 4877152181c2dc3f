// `autochroma-lab vision-demo`: the vision core end to end on the synthetic field.
// For each of the nine colours, in the paper's order: take the colour's pixels
// in the training view (the candidate region Algorithm 1 will plan for), keep
// those the map does not explain yet, choose a Gaussian or a histogram by
// Algorithm 2, UpdateColorMap, and Valid() on the training view, else
// RemoveFromMap. Then save the map atomically, reload it, segment an unseen
// view and measure accuracy against the simulator's ground truth.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "base/atomic_file.hpp"
#include "learning/color_learner.hpp"
#include "sim/synthetic_field.hpp"
#include "vision/color_map_file.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma-lab vision-demo [--out DIR] [--model gausshist|allgauss|allhist]
                              [--seed N] [--sigma-gate K]

Learns the nine colours of a synthetic RoboCup field view, builds the colour map,
segments an unseen view and compares with ground truth. Writes into DIR (default
out/vision-demo): colormap.bin, report.json, report.md, segmented.png (original
beside segmented) and colormap-slices.png (Cb x Cr slices at eight Y values).
)";

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct ColorRecord {
  std::string name;
  learning::LearnedColor learned;
  size_t region_pixels = 0;
  bool valid = false;
  double recall = 0.0;  // on the test view: truth pixels of the colour labelled as it
  size_t regions = 0;   // regions of >= 10 px in the test view
};

// Pixels of `color` in the view, from the simulator's ground truth.
std::vector<vision::Color3> truthPixels(const sim::SyntheticField& view, uint8_t color) {
  std::vector<vision::Color3> out;
  for (size_t i = 0; i < view.truth.size(); ++i) {
    if (view.truth[i] != color) continue;
    const uint8_t* px = view.frame.pixels.data() + 3 * i;
    out.push_back(vision::Color3{{px[0], px[1], px[2]}});
  }
  return out;
}

double recallOf(const vision::LabelImage& labels, const sim::SyntheticField& view, uint8_t color) {
  size_t total = 0;
  size_t right = 0;
  for (size_t i = 0; i < view.truth.size(); ++i) {
    if (view.truth[i] != color) continue;
    ++total;
    right += labels.data()[i] == color;
  }
  return total == 0 ? 0.0 : static_cast<double>(right) / static_cast<double>(total);
}

base::Status writeText(const std::string& path, const std::string& text) {
  return base::writeFileAtomically(
      path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

int visionDemoCommand(int argc, char** argv) {
  const CommandLine cli("autochroma-lab vision-demo", kHelp);
  int exit_code = 0;
  const auto parsed =
      cli.parse(argc, argv, {{"out", "model", "seed", "sigma-gate"}, {}}, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  auto policy = learning::parseModelPolicy(args.get("model", "gausshist"));
  if (!policy) return cli.fail("--model: " + policy.error(), 2);
  const auto seed = args.getInt("seed", 1);
  if (!seed) return cli.fail(seed.error(), 2);
  const auto gate = cli.intIn(args, "sigma-gate", 3, 1, 10);
  if (!gate) return cli.fail(gate.error(), 2);
  if (!args.positional.empty())
    return cli.fail("unexpected argument '" + args.positional[0] + "'", 2);
  const auto out_dir = cli.outDir(args, "out/vision-demo");
  if (!out_dir) return cli.fail("cannot create " + out_dir.error());
  const std::string& out = out_dir.value();

  const auto wall0 = Clock::now();
  const auto s = static_cast<uint64_t>(seed.value());
  const sim::SyntheticField training = sim::renderSyntheticField({.seed = s});
  // The unseen view: other noise, and the carpet lit a little differently.
  const sim::SyntheticField test =
      sim::renderSyntheticField({.lighting_gradient = 0.3, .seed = s + 1000});

  std::vector<std::string> names(sim::kFieldColorNames.begin(), sim::kFieldColorNames.end());
  vision::ColorMap map(vision::Quantizer{}, names);
  const vision::ColorMapParams map_params{.sigma_gate = static_cast<int>(gate.value())};
  learning::ColorLearnerParams learner;
  learner.policy = policy.value();
  base::Random rng(s);
  std::vector<vision::ColorModel> models(names.size());
  std::vector<ColorRecord> records(names.size());
  vision::LabelImage labels;
  double update_ms_max = 0.0;

  std::printf("vision-demo: learning %zu colours (%s), k = %lld\n", names.size(),
              args.get("model", "gausshist").c_str(), gate.value());
  for (size_t c = 0; c < names.size(); ++c) {
    ColorRecord& rec = records[c];
    rec.name = names[c];
    const auto region = truthPixels(training, static_cast<uint8_t>(c));
    rec.region_pixels = region.size();
    const auto samples = learning::selectCandidatePixels(region, map, models, learner);
    rec.learned = learning::learnColor(samples, learner, rng);
    models[c] = rec.learned.model;
    const auto t0 = Clock::now();
    map.update(models, map_params);
    update_ms_max = std::max(update_ms_max, msSince(t0));
    // Valid(): the updated map must find the colour where the region is.
    vision::segment(training.frame.view(), map, labels);
    rec.valid = recallOf(labels, training, static_cast<uint8_t>(c)) >= 0.5;
    if (!rec.valid) {
      map.remove(static_cast<vision::Label>(c));
      models[c] = std::monostate{};
    }
    std::printf("  %-9s %-9s p=%.3f  samples %5zu/%5zu  %5zu B  %s\n", rec.name.c_str(),
                std::string(vision::kindName(rec.learned.model)).c_str(), rec.learned.fit.p_value,
                rec.learned.samples, rec.region_pixels, vision::storageBytes(rec.learned.model),
                rec.valid ? "valid" : "INVALID: removed from map");
  }

  const std::string map_path = out + "/colormap.bin";
  if (const auto saved = vision::saveColorMap(map, map_path); !saved) {
    std::fprintf(stderr, "autochroma-lab vision-demo: %s\n", saved.error().c_str());
    return 1;
  }
  const auto loaded = vision::loadColorMap(map_path);
  if (!loaded) {
    std::fprintf(stderr, "autochroma-lab vision-demo: %s\n", loaded.error().c_str());
    return 1;
  }
  const bool round_trip =
      std::equal(loaded.value().cells().begin(), loaded.value().cells().end(), map.cells().begin());

  // The unseen view, segmented with the map as reloaded from disk.
  const auto t_seg = Clock::now();
  vision::segment(test.frame.view(), loaded.value(), labels);
  vision::RegionExtractor extractor;
  extractor.extract(labels, {.min_area_px = 10});
  const double segment_ms = msSince(t_seg);
  size_t labelled_truth = 0;
  size_t correct = 0;
  size_t background = 0;
  size_t background_claimed = 0;
  for (size_t i = 0; i < test.truth.size(); ++i) {
    if (test.truth[i] == sim::kBackground) {
      ++background;
      background_claimed += labels.data()[i] != vision::kUnlabeled;
    } else {
      ++labelled_truth;
      correct += labels.data()[i] == test.truth[i];
    }
  }
  const double accuracy = static_cast<double>(correct) / static_cast<double>(labelled_truth);
  const double background_fp =
      background == 0 ? 0.0
                      : static_cast<double>(background_claimed) / static_cast<double>(background);
  size_t total_storage = 0;
  for (size_t c = 0; c < names.size(); ++c) {
    records[c].recall = recallOf(labels, test, static_cast<uint8_t>(c));
    records[c].regions = extractor.regions(static_cast<vision::Label>(c)).size();
    if (records[c].valid) total_storage += vision::storageBytes(records[c].learned.model);
  }

  const vision::RgbImage original = vision::frameToRgb(test.frame.view());
  const vision::RgbImage segmented = vision::labelsToRgb(labels, loaded.value());
  vision::PictureLabels caption;
  caption.frame = false;  // the panels have theirs
  caption.title = "vision-demo: an unseen view segmented with the learnt map";
  caption.legend = vision::colorLegend(loaded.value().colorNames());
  vision::ColorMapPictureOptions map_picture;
  map_picture.title = "vision-demo colour map";
  const vision::RgbImage row =
      vision::captionedRow({{&original, "unseen view"}, {&segmented, "segmented"}});
  for (const auto& [image, name] :
       {std::pair{vision::labelled(row, caption), "segmented.png"},
        std::pair{vision::colorMapPicture(loaded.value(), map_picture), "colormap-slices.png"}}) {
    if (const auto st = vision::writePng(image, out + "/" + name); !st) {
      std::fprintf(stderr, "autochroma-lab vision-demo: %s\n", st.error().c_str());
      return 1;
    }
  }

  JsonWriter json;
  json.beginObject()
      .field("command", "vision-demo")
      .field("model", args.get("model", "gausshist"))
      .field("seed", static_cast<long long>(s))
      .field("sigma_gate", gate.value())
      .field("accuracy", accuracy)
      .field("background_false_positive_rate", background_fp)
      .field("storage_bytes", total_storage)
      .field("colormap_bytes", map.cells().size())
      .field("colormap_round_trip", round_trip)
      .field("max_update_ms", update_ms_max)
      .field("segment_and_regions_ms", segment_ms)
      .field("wall_time_s", msSince(wall0) / 1000.0);
  json.key("colors").beginArray();
  for (const ColorRecord& rec : records) {
    json.beginObject()
        .field("name", rec.name)
        .field("kind", vision::kindName(rec.learned.model))
        .field("p_value", rec.learned.fit.p_value)
        .field("samples", rec.learned.samples)
        .field("region_pixels", rec.region_pixels)
        .field("storage_bytes", vision::storageBytes(rec.learned.model))
        .field("valid", rec.valid)
        .field("test_recall", rec.recall)
        .field("test_regions", rec.regions)
        .endObject();
  }
  json.endArray().endObject();

  std::string md = "# vision-demo\n\nModel `" + args.get("model", "gausshist") + "`, seed " +
                   std::to_string(s) + ", k = " + std::to_string(gate.value()) + ".\n\n";
  char line[256];
  std::snprintf(line, sizeof line,
                "Accuracy on the unseen view: **%.2f %%** of colour pixels; background claimed: "
                "%.2f %%; models %zu B; map %zu B (round trip %s).\n\n",
                100 * accuracy, 100 * background_fp, total_storage, map.cells().size(),
                round_trip ? "exact" : "MISMATCH");
  md += line;
  md +=
      "The candidate region of each colour is its ground-truth pixels in the training view, and "
      "Valid() is the recall there: this measures the models, the map and segmentation, not "
      "finding candidates, which is the Algorithm 1 machine's job "
      "(statemachine/color_learning).\n\n";
  md += "| colour | model | p-value | samples | bytes | valid | test recall | regions |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const ColorRecord& rec : records) {
    std::snprintf(line, sizeof line, "| %s | %s | %.3f | %zu | %zu | %s | %.1f %% | %zu |\n",
                  rec.name.c_str(), std::string(vision::kindName(rec.learned.model)).c_str(),
                  rec.learned.fit.p_value, rec.learned.samples,
                  vision::storageBytes(rec.learned.model), rec.valid ? "yes" : "no",
                  100 * rec.recall, rec.regions);
    md += line;
  }
  md += "\n![original and segmented](segmented.png)\n\n![colour map slices](colormap-slices.png)\n";
  for (const auto& [path, text] :
       {std::pair{out + "/report.json", json.str() + "\n"}, std::pair{out + "/report.md", md}}) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma-lab vision-demo: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::printf(
      "vision-demo: accuracy %.2f %%, background claimed %.2f %%, models %zu B, "
      "update <= %.2f ms, segment+regions %.3f ms\nwrote %s/{colormap.bin,report.json,"
      "report.md,segmented.png,colormap-slices.png}\n",
      100 * accuracy, 100 * background_fp, total_storage, update_ms_max, segment_ms, out.c_str());
  return round_trip ? 0 : 1;
}

}  // namespace autochroma::app
