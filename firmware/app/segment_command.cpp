// `autochroma segment --map FILE IMAGE... --out DIR`: segments image files with
// a saved colour map, for checking a learnt map on recorded frames.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "base/atomic_file.hpp"
#include "vision/color_map_file.hpp"
#include "vision/image_io.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma segment --map FILE IMAGE... [--out DIR] [--min-area PX]

Segments each IMAGE (PNG, JPEG, PPM, ...; RGB, converted to YCbCr as the camera
delivers it) with the colour map FILE. Writes into DIR (default out/segment):
NAME-segmented.png (original beside segmented) for each image, report.json and
report.md with the share of pixels of each colour and the regions found.
)";

}  // namespace

int segmentCommand(int argc, char** argv) {
  const auto parsed = parseArgs(argc, argv, 2, {{"map", "out", "min-area"}, {}});
  if (!parsed) {
    std::fprintf(stderr, "autochroma segment: %s\n", parsed.error().c_str());
    return 2;
  }
  const Args& args = parsed.value();
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto min_area = args.getInt("min-area", 10);
  if (!min_area || min_area.value() < 1 || min_area.value() > 1'000'000'000) {
    std::fprintf(stderr, "autochroma segment: %s\n",
                 min_area ? "--min-area must be 1..1000000000" : min_area.error().c_str());
    return 2;
  }
  if (args.get("map").empty() || args.positional.empty()) {
    std::fprintf(stderr,
                 "autochroma segment: needs --map FILE and at least one IMAGE (see --help)\n");
    return 2;
  }
  const auto map = vision::loadColorMap(args.get("map"));
  if (!map) {
    std::fprintf(stderr, "autochroma segment: %s\n", map.error().c_str());
    return 1;
  }
  // Images are converted to YCbCr, as the camera delivers them; a map indexed
  // by another space would silently mislabel every pixel.
  if (map.value().space() != vision::ColorSpace::kYCbCr) {
    std::fprintf(stderr, "autochroma segment: %s: the map is indexed by %s, not ycbcr\n",
                 args.get("map").c_str(),
                 std::string(vision::toString(map.value().space())).c_str());
    return 1;
  }
  const std::string out = args.get("out", "out/segment");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "autochroma segment: cannot create %s: %s\n", out.c_str(),
                 ec.message().c_str());
    return 1;
  }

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
    vision::segment(frame.value().view(), map.value(), labels);
    extractor.extract(labels, {.min_area_px = static_cast<int32_t>(min_area.value())});
    // Two inputs with one name (a/x.png, b/x.png) must not overwrite each other.
    std::string stem = std::filesystem::path(path).stem().string();
    if (!used_stems.insert(stem).second) stem += "-" + std::to_string(used_stems.size());
    used_stems.insert(stem);
    const vision::RgbImage original = vision::frameToRgb(frame.value().view());
    const vision::RgbImage segmented = vision::labelsToRgb(labels, map.value());
    const std::string png = out + "/" + stem + "-segmented.png";
    if (const auto st = vision::writePng(vision::sideBySide({&original, &segmented}), png); !st) {
      std::fprintf(stderr, "autochroma segment: %s\n", st.error().c_str());
      return 1;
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
    json.endArray().endObject();
    md += "\n";
    std::printf("segment: %s -> %s (%zu regions)\n", path.c_str(), png.c_str(),
                extractor.all().size());
  }
  json.endArray().field("failures", failures).endObject();
  for (const auto& [path, text] :
       {std::pair{out + "/report.json", json.str() + "\n"}, std::pair{out + "/report.md", md}}) {
    const auto st = base::writeFileAtomically(
        path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
    if (!st) {
      std::fprintf(stderr, "autochroma segment: %s\n", st.error().c_str());
      return 1;
    }
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace autochroma::app
