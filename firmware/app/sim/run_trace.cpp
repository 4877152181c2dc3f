#include "app/sim/run_trace.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/visualize.hpp"

namespace autochroma::app {
namespace {

void drawBox(vision::RgbImage& image, const planning::ImageBox& box, vision::Color3 colour) {
  if (box.empty()) return;
  const auto put = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    std::copy(colour.c.begin(), colour.c.end(), image.at(x, y));
  };
  for (int x = box.x0; x < box.x1; ++x) {
    put(x, box.y0);
    put(x, box.y1 - 1);
  }
  for (int y = box.y0; y < box.y1; ++y) {
    put(box.x0, y);
    put(box.x1 - 1, y);
  }
}

}  // namespace

base::Expected<std::unique_ptr<RunTrace>> RunTrace::open(const std::string& dir,
                                                         const planning::WorldModel& world) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return base::Error{dir + ": " + ec.message()};
  const std::string path = dir + "/trace.csv";
  std::FILE* csv = std::fopen(path.c_str(), "w");
  if (!csv) return base::Error{path + ": cannot create"};
  std::fputs(
      "t_s,state,color,believed_x_m,believed_y_m,believed_theta_rad,true_x_m,true_y_m,"
      "true_theta_rad,target_x_m,target_y_m,target_theta_rad,predicted_x0,predicted_y0,"
      "predicted_x1,predicted_y1,sample_x0,sample_y0,sample_x1,sample_y1,found,valid,"
      "spread_m,heading_spread,effective_particles,detections\n",
      csv);
  return std::unique_ptr<RunTrace>(new RunTrace(dir, csv, world));
}

RunTrace::RunTrace(std::string dir, std::FILE* csv, const planning::WorldModel& world)
    : dir_(std::move(dir)), csv_(csv), world_(world) {}

RunTrace::~RunTrace() {
  std::fclose(csv_);
}

void RunTrace::onFrame(const SimFrame& sf) {
  const FrameTrace& f = sf.frame;
  const color_learning::RobotContext& c = f.context;
  const int color = c.currentColor();
  const std::string name = color >= 0 ? world_.colors[static_cast<size_t>(color)] : "";
  const hal::Pose2D& b = c.pose();
  const hal::Pose2D& t = sf.robot.robot().truePose();
  const hal::Pose2D& g = c.targetPose();
  const planning::ImageBox& p = c.predictedBox();
  const planning::ImageBox& s = c.sampleBox();
  std::fprintf(csv_,
               "%.3f,%s,%s,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%d,%d,%d,%d,%d,%d,%d,%d,"
               "%d,%d,",
               f.sim_time_s, f.path.c_str(), name.c_str(), b.x_m, b.y_m, b.theta_rad, t.x_m, t.y_m,
               t.theta_rad, g.x_m, g.y_m, g.theta_rad, p.x0, p.y0, p.x1, p.y1, s.x0, s.y0, s.x1,
               s.y1, c.targetRegionFound() ? 1 : 0, c.colorValid() ? 1 : 0);
  const localization::PoseEstimate e = c.poseEstimate();
  std::fprintf(csv_, "%.3f,%.3f,%.0f,", e.spread_m, e.heading_spread, e.effective_sample_size);
  // What the filter was told: landmark, bearing (deg) and distance (m, or
  // "-" when the object gave a bearing only), and why a distance is missing;
  // space-separated.
  const auto& landmarks = c.landmarks();
  const char* sep = "";
  for (const perception::Detection& d : c.detections()) {
    const std::string who =
        d.landmark >= 0 ? landmarks[static_cast<size_t>(d.landmark)].name : std::string("ball");
    std::fprintf(csv_, "%s%s@%.1f", sep, who.c_str(), d.bearing_rad * 180 / std::numbers::pi);
    if (d.has_distance) {
      std::fprintf(csv_, "/%.2f", d.distance_m);
    } else {
      std::fputs("/-", csv_);
    }
    // Cut by the image border, an edge hidden by something in front.
    if (d.clipped) std::fputs("/cut", csv_);
    if (d.occluded) std::fputs("/hidden", csv_);
    sep = " ";
  }
  std::fputc('\n', csv_);
  const bool validating = f.path.find("Validating") != std::string::npos &&
                          last_path_.find("Validating") == std::string::npos;
  if (validating) snapshot(sf, "valid-check");
  if (next_snapshot_ < snapshot_times_s_.size() &&
      f.sim_time_s >= snapshot_times_s_[next_snapshot_]) {
    snapshot(sf, "at");
    while (next_snapshot_ < snapshot_times_s_.size() &&
           f.sim_time_s >= snapshot_times_s_[next_snapshot_])
      ++next_snapshot_;
  }
  // The colour changed without this one being learnt: it was given up.
  if (last_color_ >= 0 && color != last_color_ && !c.learnt(last_color_))
    snapshot(sf, "gave-up-" + world_.colors[static_cast<size_t>(last_color_)]);
  last_path_ = f.path;
  last_color_ = color;
}

void RunTrace::snapshotAt(std::vector<double> times_s) {
  std::sort(times_s.begin(), times_s.end());
  snapshot_times_s_ = std::move(times_s);
  next_snapshot_ = 0;
}

void RunTrace::snapshot(const SimFrame& sf, const std::string& why) {
  const FrameTrace& f = sf.frame;
  const color_learning::RobotContext& c = f.context;
  vision::RgbImage frame = vision::frameToRgb(sf.robot.lastView().frame.view());
  drawBox(frame, c.predictedBox(), {{255, 255, 0}});
  drawBox(frame, c.sampleBox(), {{0, 255, 255}});
  const vision::RgbImage labels = vision::labelsToRgb(c.labels(), f.map);
  char name[128];
  std::snprintf(name, sizeof name, "/%04d-%07.1fs-%s.png", snapshots_++, f.sim_time_s, why.c_str());
  char when[64];
  std::snprintf(when, sizeof when, "t = %.1f s: ", f.sim_time_s);
  vision::PictureLabels caption;
  caption.frame = false;  // the panels have theirs
  caption.title = when + why + " (" + f.path + ")";
  caption.legend = {{{{255, 255, 0}}, "predicted box"}, {{{0, 255, 255}}, "sample box"}};
  const std::vector<vision::LegendEntry> colors = vision::colorLegend(f.map.colorNames());
  caption.legend.insert(caption.legend.end(), colors.begin(), colors.end());
  const vision::RgbImage row =
      vision::captionedRow({{&frame, "camera view"}, {&labels, "segmented with the map"}});
  (void)vision::writePng(vision::labelled(row, caption), dir_ + name);
}

}  // namespace autochroma::app
