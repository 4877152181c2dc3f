// `autochroma-lab render --world W --out DIR`: what the simulator's camera sees, and
// the ground truth behind it, for looking at a world before learning in it.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/data_path.hpp"
#include "sim/renderer.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/visualize.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma-lab render --world FILE [--pose X,Y,THETA_DEG] [--tilt DEG] [--seed N]
                         [--out DIR]

Renders the simulator's camera view from each of the world's test views (or
from --pose, metres and degrees) at the lens height of the world's camera.
Writes into DIR (default out/render) view-N.png: the camera frame beside its
ground truth (colour of each labelled pixel; grey: no colour; dimmed: above
the horizon, not scored).
)";

vision::RgbImage truthImage(const sim::RenderedView& view, const std::vector<std::string>& colors) {
  vision::RgbImage img(view.frame.width_px, view.frame.height_px);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const size_t i =
          static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x);
      const uint8_t t = view.truth[i];
      vision::Color3 c = vision::kUnlabeledDisplay;
      if (t != sim::kNoLabel && t < colors.size())
        c = vision::displayColor(colors[t], static_cast<vision::Label>(t));
      const int dim = view.scored[i] != 0 || t == sim::kNoLabel ? 1 : 2;
      uint8_t* p = img.at(x, y);
      for (int k = 0; k < 3; ++k)
        p[k] = static_cast<uint8_t>(c[static_cast<size_t>(k)] / dim);
    }
  }
  return img;
}

}  // namespace

int renderCommand(int argc, char** argv) {
  const CommandLine cli("autochroma-lab render", kHelp);
  int exit_code = 0;
  const auto parsed =
      cli.parse(argc, argv, {{"world", "pose", "tilt", "seed", "out"}, {}}, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("world").empty()) return cli.fail("needs --world FILE (see --help)", 2);
  const auto seed = args.getInt("seed", 1);
  if (!seed) return cli.fail(seed.error(), 2);
  const auto world = planning::loadWorldOrConfig(findDataFile(args.get("world")));
  if (!world) return cli.fail(world.error(), 1);
  constexpr double kDeg = std::numbers::pi / 180.0;
  double tilt_deg = 0.0;
  if (!args.get("tilt").empty() && std::sscanf(args.get("tilt").c_str(), "%lf", &tilt_deg) != 1) {
    return cli.fail("--tilt: not a number: " + args.get("tilt"), 2);
  }
  std::vector<hal::Pose2D> poses;
  if (!args.get("pose").empty()) {
    double x = 0, y = 0, th = 0;
    if (std::sscanf(args.get("pose").c_str(), "%lf,%lf,%lf", &x, &y, &th) != 3) {
      return cli.fail("--pose: want X,Y,THETA_DEG, got " + args.get("pose"), 2);
    }
    poses.push_back({x, y, th * kDeg});
  } else {
    for (const auto& p : world.value().test_views())
      poses.push_back({p.x_m(), p.y_m(), p.theta_deg() * kDeg});
    if (poses.empty()) poses.push_back(planning::startPose(world.value()));
  }
  const auto scene = sim::buildScene(world.value());
  if (!scene) return cli.fail(scene.error(), 1);
  const auto out_dir = cli.outDir(args, "out/render");
  if (!out_dir) return cli.fail(out_dir.error());
  const std::string& out = out_dir.value();
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(world.value()));
  base::Random rng(static_cast<uint64_t>(seed.value()));
  sim::RenderedView view;
  for (size_t i = 0; i < poses.size(); ++i) {
    renderer.render({poses[i].x_m, poses[i].y_m, planning::cameraHeight(world.value()),
                     poses[i].theta_rad, tilt_deg * kDeg},
                    rng, view);
    const vision::RgbImage frame = vision::frameToRgb(view.frame.view());
    const vision::RgbImage truth = truthImage(view, scene.value().colors);
    const std::string path = out + "/view-" + std::to_string(i) + ".png";
    char pose[96];
    std::snprintf(pose, sizeof pose, "pose (%.2f m, %.2f m, %.0f deg), tilt %.0f deg", poses[i].x_m,
                  poses[i].y_m, poses[i].theta_rad / kDeg, tilt_deg);
    vision::PictureLabels caption;
    caption.frame = false;  // the panels have theirs
    caption.title = world.value().name() + " view " + std::to_string(i) + ": " + pose;
    caption.legend = vision::colorLegend(scene.value().colors);
    caption.legend.back().name = "background";
    caption.notes = {"ground truth dimmed where a pixel is not scored"};
    const vision::RgbImage row =
        vision::captionedRow({{&frame, "rendered camera view"}, {&truth, "ground truth"}});
    if (const auto written = vision::writePng(vision::labelled(row, caption), path); !written)
      return cli.fail(written.error());
    std::printf("%s  pose (%.2f, %.2f, %.0f deg)\n", path.c_str(), poses[i].x_m, poses[i].y_m,
                poses[i].theta_rad / kDeg);
  }
  return 0;
}

}  // namespace autochroma::app
