// `autochroma calibrate --images DIR --board 9x6 --square-mm 25 [--robot FILE]`:
// the camera's lens from photographs of a flat chessboard (firmware/
// calibration), printed, reported in --out, and written into a robot
// description's camera.intrinsics with the rest of the file untouched.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "app/run_output.hpp"
#include "base/atomic_file.hpp"
#include "calibration/board.hpp"
#include "calibration/board_detection.hpp"
#include "calibration/camera_calibration.hpp"
#include "calibration/intrinsics_splice.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma calibrate --images DIR --board COLUMNSxROWS --square-mm MM
                            [--robot FILE] [--out DIR] [--min-views N] [--k3]

Calibrates the camera from photographs of a flat chessboard: OpenCV finds
the board's inner corners in every image of DIR (.png, .jpg, .jpeg, .bmp,
.ppm, .pgm, .tif, .tiff), refines them to a fraction of a pixel, and fits a
pinhole with Brown-Conrady distortion. Take the photographs with the robot's
own camera at the size it runs at, the board filling different parts of the
view (the corners too, where distortion shows) at different tilts.

Prints fx, fy, cx, cy, k1, k2, p1, p2, k3 and the RMS reprojection error, and
writes into DIR (default out/calibrate) corners.png (the corners found on the
first view: check they sit on the board), report.json and report.md (every
value, each view's error, the images without the board).

  --board       the inner corners (where four squares meet) across and down:
                a board of 10 x 7 squares is 9x6
  --square-mm   a square's side, in millimetres
  --robot FILE  also write the result into FILE's camera { intrinsics { } }:
                only that block changes (comments and layout stay), the result
                is checked as a robot description before the file is replaced
                (atomically), and the images must be the camera's width_px x
                height_px
  --min-views N refuse with fewer views showing the board (default 10, at least 3)
  --k3          fit k3 too (default: held at 0, since the firmware corrects with
                k1 and k2 only and a free k3 skews them)
)";

base::Expected<double> positiveNumber(const Args& args, const std::string& option) {
  const std::string text = args.get(option);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || errno != 0 || end == text.c_str() || *end != '\0' || !(v > 0.0))
    return base::Error{"--" + option + " '" + text + "': not a positive number"};
  return v;
}

std::string todayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &tm);
  return text;
}

std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

const calibration::ViewFit& worstView(const calibration::CameraCalibration& c) {
  const calibration::ViewFit* worst = &c.views.front();
  for (const calibration::ViewFit& v : c.views) {
    if (v.rms_px > worst->rms_px) worst = &v;
  }
  return *worst;
}

std::string reportJson(const calibration::CameraCalibration& c, const calibration::BoardSpec& b,
                       const std::string& images, int total) {
  JsonWriter j;
  j.beginObject().field("command", "calibrate").field("images", images);
  j.key("board").beginObject();
  j.field("inner_corners", b.text()).field("square_mm", b.square_mm).endObject();
  j.field("image_width_px", c.width_px).field("image_height_px", c.height_px);
  j.key("intrinsics").beginObject();
  j.field("fx_px", c.fx).field("fy_px", c.fy).field("cx_px", c.cx).field("cy_px", c.cy);
  j.field("k1", c.k1).field("k2", c.k2).field("p1", c.p1).field("p2", c.p2).field("k3", c.k3);
  j.field("k3_fitted", c.k3_fitted).endObject();
  j.field("rms_reprojection_px", c.rms_px);
  j.field("images_total", total).field("views_used", c.views.size());
  j.key("views").beginArray();
  for (const calibration::ViewFit& v : c.views)
    j.beginObject().field("file", v.file).field("rms_px", v.rms_px).endObject();
  j.endArray();
  j.key("board_not_found").beginArray();
  for (const std::string& f : c.missed)
    j.value(f);
  j.endArray();
  j.endObject();
  return j.str() + "\n";
}

std::string reportMarkdown(const calibration::CameraCalibration& c, const calibration::BoardSpec& b,
                           const std::string& images, int total) {
  std::string md = "# Camera calibration\n\n";
  md += "From `" + images + "`: " + std::to_string(c.views.size()) + " of " +
        std::to_string(total) + " images show the " + b.text() + " board (" +
        fixed(b.square_mm, 1) + " mm squares), " + std::to_string(c.width_px) + "x" +
        std::to_string(c.height_px) + " px.\n\n";
  md += "| fx | fy | cx | cy | k1 | k2 | p1 | p2 | k3 | RMS |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  md += "| " + fixed(c.fx, 2) + " | " + fixed(c.fy, 2) + " | " + fixed(c.cx, 2) + " | " +
        fixed(c.cy, 2) + " | " + fixed(c.k1, 4) + " | " + fixed(c.k2, 4) + " | " + fixed(c.p1, 5) +
        " | " + fixed(c.p2, 5) + " | " + fixed(c.k3, 4) + (c.k3_fitted ? "" : " (held)") + " | " +
        fixed(c.rms_px, 3) + " px |\n\n";
  md += "![corners on the first view](corners.png)\n\n| view | RMS (px) |\n|---|---|\n";
  for (const calibration::ViewFit& v : c.views)
    md += "| " + name(v.file) + " | " + fixed(v.rms_px, 3) + " |\n";
  if (!c.missed.empty()) {
    md += "\nNo board found in:";
    for (const std::string& f : c.missed)
      md += " " + name(f);
    md += "\n";
  }
  return md;
}

void printResult(const calibration::CameraCalibration& c, const calibration::BoardSpec& b,
                 int total) {
  std::printf("calibrate: %zu of %d images show the %s board (%g mm squares), %dx%d px\n",
              c.views.size(), total, b.text().c_str(), b.square_mm, c.width_px, c.height_px);
  std::printf("  fx %.2f px  fy %.2f px  cx %.2f px  cy %.2f px\n", c.fx, c.fy, c.cx, c.cy);
  std::printf("  k1 %.4f  k2 %.4f  p1 %.5f  p2 %.5f  k3 %.4f%s\n", c.k1, c.k2, c.p1, c.p2, c.k3,
              c.k3_fitted ? "" : " (held at 0)");
  const calibration::ViewFit& worst = worstView(c);
  std::printf("  RMS reprojection error %.3f px (worst view %s, %.3f px)\n", c.rms_px,
              name(worst.file).c_str(), worst.rms_px);
  if (!c.missed.empty()) {
    std::printf("  no board in:");
    for (const std::string& f : c.missed)
      std::printf(" %s", name(f).c_str());
    std::printf("\n");
  }
}

}  // namespace

int calibrateCommand(int argc, char** argv) {
  const CommandLine cli("autochroma calibrate", kHelp);
  int exit_code = 0;
  const auto parsed =
      cli.parse(argc, argv, {{"images", "board", "square-mm", "robot", "out", "min-views"}, {"k3"}},
                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("images").empty() || args.get("board").empty() || args.get("square-mm").empty() ||
      !args.positional.empty()) {
    return cli.fail("needs --images DIR, --board COLUMNSxROWS and --square-mm MM (see --help)", 2);
  }
  const auto square = positiveNumber(args, "square-mm");
  if (!square) return cli.fail(square.error(), 2);
  const auto board = calibration::parseBoard(args.get("board"), square.value());
  if (!board) return cli.fail(board.error(), 2);
  const auto min_views = cli.intIn(args, "min-views", 10, 3, 10000);
  if (!min_views) return cli.fail(min_views.error(), 2);
  const std::string robot = args.get("robot");
  if (!robot.empty()) {
    // Before minutes of corner search, not after.
    if (const auto text = base::readFile(robot); !text) return cli.fail("--robot: " + text.error());
  }

  const std::string images = args.get("images");
  const auto files = calibration::calibrationImages(images);
  if (!files) return cli.fail(files.error());
  if (files.value().empty()) {
    return cli.fail("--images " + images +
                    ": no images in it (.png, .jpg, .jpeg, .bmp, .ppm, .pgm, .tif, .tiff)");
  }
  const int total = static_cast<int>(files.value().size());
  const auto detections = calibration::detectBoards(files.value(), board.value());
  if (!detections) return cli.fail(detections.error());
  calibration::CalibrationOptions options;
  options.min_views = static_cast<int>(min_views.value());
  options.fit_k3 = args.has("k3");
  const auto result = calibration::calibrate(detections.value(), board.value(), options);
  if (!result) return cli.fail(result.error());
  const calibration::CameraCalibration& c = result.value();
  printResult(c, board.value(), total);

  const auto out_dir = cli.outDir(args, "out/calibrate");
  if (!out_dir) return cli.fail("cannot create " + out_dir.error());
  const std::string& out = out_dir.value();
  for (const calibration::ViewDetection& v : detections.value().views) {
    if (!v.found) continue;
    if (auto s = calibration::writeCornersPicture(v, board.value(), out + "/corners.png"); !s)
      return cli.fail(s.error());
    break;
  }
  if (auto s = writeText(out + "/report.json", reportJson(c, board.value(), images, total)); !s)
    return cli.fail(s.error());
  if (auto s = writeText(out + "/report.md", reportMarkdown(c, board.value(), images, total)); !s)
    return cli.fail(s.error());
  std::printf("wrote %s/corners.png, report.json, report.md\n", out.c_str());

  if (!robot.empty()) {
    const std::string note = "autochroma calibrate: " + std::to_string(c.views.size()) +
                             " views of a " + board.value().text() + " board, " +
                             fixed(board.value().square_mm, 1) + " mm squares, " + todayUtc();
    if (auto s = calibration::writeIntrinsicsInto(robot, c, note); !s) return cli.fail(s.error());
    std::printf("wrote camera.intrinsics into %s\n", robot.c_str());
  }
  return 0;
}

}  // namespace autochroma::app
