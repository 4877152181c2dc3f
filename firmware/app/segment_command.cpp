// `autochroma segment --map FILE IMAGE... --out DIR`: segments image files with
// a saved colour map, for checking a learnt map on recorded frames; with
// --labels DIR it also scores the map against hand-labelled masks.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "app/labelled_report.hpp"
#include "base/atomic_file.hpp"
#include "vision/color_map_file.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/label_classes.hpp"
#include "vision/labelled_frames.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma segment --map FILE IMAGE... [--out DIR] [--min-area PX]
                          [--labels DIR [--classes SPEC] [--negatives NAME]]

Segments each IMAGE (PNG, JPEG, PPM, ...; RGB, converted to YCbCr as the camera
delivers it) with the colour map FILE. Writes into DIR (default out/segment):
NAME-segmented.png (original beside segmented) for each image, report.json and
report.md with the share of pixels of each colour and the regions found.

With --labels DIR, each IMAGE's mask DIR/NAME_mask.png (8-bit, values as SPEC
says; default "0=background,1=ball,2-5=ignore", 255 always ignore) scores the
map: per colour of the map that SPEC names, precision, recall and F per image
and pooled over all, and NAME-COLOUR-overlay.png for each colour but the
negatives (default background): true positives green, false positives red,
false negatives blue, on the dimmed image. A colour of SPEC the map lacks
scores recall 0.
)";

}  // namespace

int segmentCommand(int argc, char** argv) {
  const CommandLine cli("autochroma segment", kHelp);
  int exit_code = 0;
  const auto parsed = cli.parse(
      argc, argv, {{"map", "out", "min-area", "labels", "classes", "negatives"}, {}}, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  const auto min_area = cli.intIn(args, "min-area", 10, 1, 1'000'000'000);
  if (!min_area) return cli.fail(min_area.error(), 2);
  if (args.get("map").empty() || args.positional.empty())
    return cli.fail("needs --map FILE and at least one IMAGE (see --help)", 2);
  const auto map = vision::loadColorMap(args.get("map"));
  if (!map) return cli.fail(map.error());
  // Images are converted to YCbCr, as the camera delivers them; a map indexed
  // by another space would silently mislabel every pixel.
  if (map.value().space() != vision::ColorSpace::kYCbCr) {
    return cli.fail(args.get("map") + ": the map is indexed by " +
                    std::string(vision::toString(map.value().space())) + ", not ycbcr");
  }
  const bool scoring = !args.get("labels").empty();
  if (!scoring && (!args.get("classes").empty() || !args.get("negatives").empty()))
    return cli.fail("--classes and --negatives need --labels DIR", 2);
  const std::string spec = args.get("classes", std::string(vision::kRealdataClassSpec));
  const auto classes = vision::parseLabelClasses(spec, "--classes");
  if (!classes) return cli.fail(classes.error(), 2);
  const std::string negatives = args.get("negatives", "background");
  const std::vector<int> class_of_label = vision::classOfLabels(map.value(), classes.value());
  const auto class_count = static_cast<size_t>(classes.value().classCount());
  std::vector<vision::ClassCounts> pooled(class_count);
  const auto out_dir = cli.outDir(args, "out/segment");
  if (!out_dir) return cli.fail("cannot create " + out_dir.error());
  const std::string& out = out_dir.value();

  JsonWriter json;
  json.beginObject().field("command", "segment").field("map", args.get("map"));
  json.key("images").beginArray();
  std::string md = "# segment\n\nMap `" + args.get("map") + "`.\n\n";
  vision::LabelImage labels;
  vision::RegionExtractor extractor;
  int failures = 0;
  std::set<std::string> used_stems;
  for (const std::string& path : args.positional) {
    const auto frame = vision::readImageAsFrame(path);
    if (!frame) {
      std::fprintf(stderr, "autochroma segment: %s\n", frame.error().c_str());
      ++failures;
      continue;
    }
    base::Expected<vision::TruthImage> truth = vision::TruthImage{};
    if (scoring) {
      const std::string mask = vision::maskPathFor(path, args.get("labels"));
      truth =
          vision::readTruth(mask, frame.value().width_px, frame.value().height_px, classes.value());
      if (!truth) {
        std::fprintf(stderr, "autochroma segment: %s\n", truth.error().c_str());
        ++failures;
        continue;
      }
    }
    vision::segment(frame.value().view(), map.value(), labels);
    extractor.extract(labels, {.min_area_px = static_cast<int32_t>(min_area.value())});
    // Two inputs with one name (a/x.png, b/x.png) must not overwrite each other.
    std::string stem = std::filesystem::path(path).stem().string();
    if (!used_stems.insert(stem).second) stem += "-" + std::to_string(used_stems.size());
    used_stems.insert(stem);
    const vision::RgbImage original = vision::frameToRgb(frame.value().view());
    const vision::RgbImage segmented = vision::labelsToRgb(labels, map.value());
    const std::string png = out + "/" + stem + "-segmented.png";
    vision::PictureLabels caption;
    caption.frame = false;  // the panels have theirs
    caption.title = std::filesystem::path(path).filename().string() + " segmented with " +
                    std::filesystem::path(args.get("map")).filename().string();
    caption.legend = vision::colorLegend(map.value().colorNames());
    const vision::RgbImage row =
        vision::captionedRow({{&original, "input"}, {&segmented, "segmented"}});
    if (const auto st = vision::writePng(vision::labelled(row, caption), png); !st) {
      return cli.fail(st.error());
    }
    const double pixels = static_cast<double>(labels.data().size());
    json.beginObject()
        .field("image", path)
        .field("width", labels.width())
        .field("height", labels.height());
    json.key("colors").beginArray();
    md += "## " + path + "\n\n![" + stem + "](" + stem +
          "-segmented.png)\n\n| colour | pixels % | regions |\n|---|---|---|\n";
    for (int c = 0; c < map.value().colorCount(); ++c) {
      const auto label = static_cast<vision::Label>(c);
      const auto count = std::count(labels.data().begin(), labels.data().end(), label);
      const auto regions = extractor.regions(label);
      const std::string& name = map.value().colorNames()[static_cast<size_t>(c)];
      json.beginObject()
          .field("name", name)
          .field("fraction", static_cast<double>(count) / pixels)
          .field("regions", regions.size())
          .field("largest_region_px", regions.empty() ? 0 : regions.front().area_px)
          .endObject();
      char line[160];
      std::snprintf(line, sizeof line, "| %s | %.2f | %zu |\n", name.c_str(),
                    100.0 * static_cast<double>(count) / pixels, regions.size());
      md += line;
    }
    json.endArray();
    if (scoring) {
      const auto counts =
          vision::scoreLabels(labels, truth.value(), class_of_label, static_cast<int>(class_count));
      md += "\n| colour | TP | FP | FN | precision | recall | F |\n|---|---|---|---|---|---|---|\n";
      json.key("scores").beginArray();
      for (size_t c = 0; c < class_count; ++c) {
        const std::string& name = classes.value().names[c];
        pooled[c] += counts[c];
        json.beginObject().field("name", name);
        countsJson(json, counts[c]);
        json.endObject();
        md += "| " + name + " | " + countsRow(counts[c]) + " |\n";
        if (name == negatives) continue;
        const std::string overlay = out + "/" + stem + "-" + name + "-overlay.png";
        vision::PictureLabels overlay_caption;
        overlay_caption.title = stem + ": " + name + " against the hand-labelled mask";
        overlay_caption.legend = {{vision::kTruePositiveDisplay, "true positive"},
                                  {vision::kFalsePositiveDisplay, "false positive"},
                                  {vision::kFalseNegativeDisplay, "false negative"}};
        overlay_caption.notes = {"elsewhere the frame, dimmed"};
        const auto st = vision::writePng(
            vision::labelled(vision::scoreOverlay(original, labels, truth.value(), class_of_label,
                                                  static_cast<int>(c)),
                             overlay_caption),
            overlay);
        if (!st) return cli.fail(st.error());
        md += "\n![" + name + " overlay](" + stem + "-" + name + "-overlay.png)\n";
      }
      json.endArray();
    }
    json.endObject();
    md += "\n";
    std::printf("segment: %s -> %s (%zu regions)\n", path.c_str(), png.c_str(),
                extractor.all().size());
  }
  json.endArray();
  if (scoring) {
    md +=
        "## Pooled over every image\n\n| colour | TP | FP | FN | precision | recall | F |\n"
        "|---|---|---|---|---|---|---|\n";
    json.field("labels", args.get("labels")).field("classes", spec);
    json.key("pooled").beginArray();
    for (size_t c = 0; c < class_count; ++c) {
      const std::string& name = classes.value().names[c];
      json.beginObject().field("name", name);
      countsJson(json, pooled[c]);
      json.endObject();
      md += "| " + name + " | " + countsRow(pooled[c]) + " |\n";
      std::printf("segment: %s: precision %s recall %s F %s\n", name.c_str(),
                  ratioText(pooled[c].precision()).c_str(), ratioText(pooled[c].recall()).c_str(),
                  ratioText(pooled[c].f()).c_str());
    }
    json.endArray();
  }
  json.field("failures", failures).endObject();
  for (const auto& [path, text] :
       {std::pair{out + "/report.json", json.str() + "\n"}, std::pair{out + "/report.md", md}}) {
    const auto st = base::writeFileAtomically(
        path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
    if (!st) {
      return cli.fail(st.error());
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace autochroma::app
