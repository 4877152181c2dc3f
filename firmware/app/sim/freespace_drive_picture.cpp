#include "app/sim/freespace_drive_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "app/sim/plot_canvas.hpp"

namespace autochroma::app {
namespace {

struct View {
  double x_min, y_max, px_per_m;
  cv::Point at(double x, double y) const {
    return {static_cast<int>(std::lround((x - x_min) * px_per_m)),
            static_cast<int>(std::lround((y_max - y) * px_per_m))};
  }
};

// A point of the robot's own frame (it began at `start`) in the world.
cv::Point worldOf(const View& v, const hal::Pose2D& start, double x, double y) {
  const double c = std::cos(start.theta_rad), s = std::sin(start.theta_rad);
  return v.at(start.x_m + c * x - s * y, start.y_m + s * x + c * y);
}

// P(obstacle) of the robot's map at a point of its own frame, and whether
// it has seen the point.
bool mapAt(const DriveTrial& trial, double x, double y, double& p_obstacle) {
  const auto& driver = *trial.run.driver;
  switch (trial.sensing) {
    case freespace::drive::Sensing::kCamera:
      if (!driver.fusedMap().seen(x, y)) return false;
      p_obstacle = driver.fusedMap().probabilityOccupied(x, y);
      return true;
    case freespace::drive::Sensing::kLaser: {
      const double p = driver.laserGrid().probabilityOccupied(x, y);
      if (std::abs(p - 0.5) < 1e-6) return false;
      p_obstacle = p;
      return true;
    }
    case freespace::drive::Sensing::kBlind:
      return false;
  }
  return false;
}

}  // namespace

cv::Mat drivePicture(const sim::Scene& scene, const DriveTrial& trial, const MazeRoute& route,
                     double px_per_m) {
  const int w = static_cast<int>(std::ceil((scene.room_x_max - scene.room_x_min) * px_per_m));
  const int h = static_cast<int>(std::ceil((scene.room_y_max - scene.room_y_min) * px_per_m));
  cv::Mat img(h + 36, w, CV_8UC3, cv::Scalar(236, 236, 236));
  cv::Mat map_area = img(cv::Rect(0, 36, w, h));
  const View mv{scene.room_x_min, scene.room_y_max, px_per_m};

  // The robot's map, sampled at each pixel's world point taken into its frame.
  if (trial.run.driver) {
    const hal::Pose2D& s0 = trial.start;
    const double c = std::cos(s0.theta_rad), s = std::sin(s0.theta_rad);
    for (int row = 0; row < h; ++row) {
      auto* px = map_area.ptr<cv::Vec3b>(row);
      const double wy = mv.y_max - (row + 0.5) / px_per_m;
      for (int col = 0; col < w; ++col) {
        const double wx = mv.x_min + (col + 0.5) / px_per_m;
        const double dx = wx - s0.x_m, dy = wy - s0.y_m;
        double p = 0.0;
        if (!mapAt(trial, c * dx + s * dy, -s * dx + c * dy, p)) continue;
        // Free white, obstacle a light red, by P(obstacle).
        const auto t = static_cast<float>(std::clamp(p, 0.0, 1.0));
        px[col] = cv::Vec3b(255, static_cast<uint8_t>(255 - 120 * t),
                            static_cast<uint8_t>(255 - 120 * t));
      }
    }
  }
  // The truth: walls and crates.
  for (const sim::Solid& solid : scene.solids) {
    if (solid.aabb_max[2] < 0.02F) continue;
    std::vector<cv::Point> corners;
    for (const auto& [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double lx = sx * solid.half[0], ly = sy * solid.half[1];
      corners.push_back(mv.at(solid.center[0] + solid.cos_yaw * lx - solid.sin_yaw * ly,
                              solid.center[1] + solid.sin_yaw * lx + solid.cos_yaw * ly));
    }
    cv::fillConvexPoly(map_area, corners, cv::Scalar(70, 70, 70), cv::LINE_AA);
  }
  // The route, as the robot was given it (world frame).
  const auto& follower = trial.run.driver->route();
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    const bool reached = follower.outcome(i) == freespace::drive::RouteFollower::Outcome::kReached;
    const cv::Point p = mv.at(route.waypoints[i].x_m, route.waypoints[i].y_m);
    cv::circle(map_area, p, 5, reached ? cv::Scalar(40, 170, 40) : cv::Scalar(200, 40, 40), 2,
               cv::LINE_AA);
  }
  // The paths: believed (orange) under true (blue).
  std::vector<cv::Point> believed, truth;
  for (const hal::Pose2D& p : trial.run.believed_path)
    believed.push_back(worldOf(mv, trial.start, p.x_m, p.y_m));
  for (const hal::Pose2D& p : trial.true_path)
    truth.push_back(mv.at(p.x_m, p.y_m));
  if (believed.size() > 1)
    cv::polylines(map_area, believed, false, cv::Scalar(240, 150, 30), 1, cv::LINE_AA);
  if (truth.size() > 1)
    cv::polylines(map_area, truth, false, cv::Scalar(30, 80, 220), 2, cv::LINE_AA);
  cv::circle(map_area, mv.at(route.start.x_m, route.start.y_m), 6, cv::Scalar(30, 80, 220), -1,
             cv::LINE_AA);
  for (const hal::Pose2D& p : trial.collision_poses)
    cv::circle(map_area, mv.at(p.x_m, p.y_m), 9, cv::Scalar(220, 0, 0), 2, cv::LINE_AA);

  char title[200];
  std::snprintf(title, sizeof title, "%s  route %d  seed %llu:  %zu/%zu waypoints, %u collisions,",
                freespace::drive::toString(trial.sensing), trial.route,
                static_cast<unsigned long long>(trial.seed), trial.run.reached, trial.run.waypoints,
                trial.collisions);
  plotText(img, title, 6, 15, 0.42);
  std::snprintf(title, sizeof title, "clearance min %.2f m, median %.2f m, %.0f s",
                trial.min_clearance_m, trial.median_clearance_m, trial.run.time_s);
  plotText(img, title, 6, 31, 0.42);
  return img;
}

std::vector<vision::LegendEntry> driveLegend() {
  return {{{{255, 255, 255}}, "map: free"},       {{{255, 135, 135}}, "map: obstacle"},
          {{{236, 236, 236}}, "outside the map"}, {{{70, 70, 70}}, "walls, crates (truth)"},
          {{{30, 80, 220}}, "true path, start"},  {{{240, 150, 30}}, "believed path"},
          {{{40, 170, 40}}, "waypoint reached"},  {{{200, 40, 40}}, "waypoint given up"},
          {{{220, 0, 0}}, "collision (ring)"}};
}

vision::RgbImage drivePage(const cv::Mat& pictures, const std::string& title) {
  vision::PictureLabels labels;
  labels.title = title;
  labels.legend = driveLegend();
  labels.frame = false;
  return vision::labelled(toRgbImage(pictures), labels);
}

cv::Mat tilePictures(const std::vector<std::vector<cv::Mat>>& rows, int gap) {
  int width = 0, height = 0;
  for (const auto& row : rows) {
    int w = 0, h = 0;
    for (const cv::Mat& m : row) {
      w += m.cols + gap;
      h = std::max(h, m.rows);
    }
    width = std::max(width, w);
    height += h + gap;
  }
  cv::Mat out(std::max(1, height), std::max(1, width), CV_8UC3, cv::Scalar(255, 255, 255));
  int y = 0;
  for (const auto& row : rows) {
    int x = 0, h = 0;
    for (const cv::Mat& m : row) {
      m.copyTo(out(cv::Rect(x, y, m.cols, m.rows)));
      x += m.cols + gap;
      h = std::max(h, m.rows);
    }
    y += h + gap;
  }
  return out;
}

}  // namespace autochroma::app
