// A hand-drawn label image of what the camera sees: each object is painted as
// the flat, camera-facing shape planning::expectedView projects it to (an
// upright rectangle for a beacon band or a goal, a disc for the ball), far ones
// first. The projection is written out here again, not taken from the
// detector, so a convention the detector gets wrong shows up as an error.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::testing {

class Scene {
 public:
  explicit Scene(const hal::Pose2D& robot, const hal::CameraPose& lens = {0.18, 0.0, 0.0},
                 const hal::CameraIntrinsics& camera = {})
      : camera_(camera), robot_(robot), lens_(lens) {
    focal_h_ = (camera.width_px / 2.0) / std::tan(camera.fov_horizontal_rad / 2);
    focal_v_ = (camera.height_px / 2.0) / std::tan(camera.fov_vertical_rad / 2);
    clear();
  }

  void clear() {
    image_.resize(camera_.width_px, camera_.height_px);
    std::fill(image_.data().begin(), image_.data().end(), vision::kUnlabeled);
  }

  // True bearing (robot frame) and horizontal distance from the lens to (x, y).
  double bearingTo(double x_m, double y_m) const {
    return hal::wrapAngle(std::atan2(y_m - robot_.y_m, x_m - robot_.x_m) - robot_.theta_rad);
  }
  double distanceTo(double x_m, double y_m) const {
    return std::hypot(x_m - robot_.x_m, y_m - robot_.y_m);
  }

  // An upright rectangle of `width_m` facing the camera, from z_bottom to z_top.
  void drawUpright(vision::Label color, double x_m, double y_m, double z_bottom_m, double z_top_m,
                   double width_m) {
    const double d = distanceTo(x_m, y_m);
    const double b = bearingTo(x_m, y_m) - lens_.pan_rad;
    const double half = std::atan(width_m / 2 / d);
    if (std::abs(b) + half > 1.4) return;  // behind or beside the camera
    fill(color, column(b + half), column(b - half), row(z_top_m, d), row(z_bottom_m, d), false);
  }

  // A sphere: a disc of the angular diameter its range gives.
  void drawBall(vision::Label color, double x_m, double y_m, double z_m, double diameter_m) {
    const double d = distanceTo(x_m, y_m);
    const double b = bearingTo(x_m, y_m) - lens_.pan_rad;
    const double dz = z_m - lens_.height_m;
    const double half = std::asin(diameter_m / 2 / std::hypot(d, dz));
    if (std::abs(b) + half > 1.4) return;
    const double e = std::atan2(dz, d);
    fill(color, column(b + half), column(b - half), rowOfElevation(e + half),
         rowOfElevation(e - half), true);
  }

  // The floor inside `bounds`: every pixel whose ray meets the floor there.
  void drawFloor(vision::Label color, const planning::FieldBounds& bounds) {
    for (int j = 0; j < camera_.height_px; ++j) {
      const double e = lens_.tilt_rad + std::atan((camera_.height_px / 2.0 - (j + 0.5)) / focal_v_);
      if (e >= -1e-6) continue;
      const double d = lens_.height_m / std::tan(-e);
      for (int i = 0; i < camera_.width_px; ++i) {
        const double b = robot_.theta_rad + lens_.pan_rad +
                         std::atan((camera_.width_px / 2.0 - (i + 0.5)) / focal_h_);
        const double x = robot_.x_m + d * std::cos(b);
        const double y = robot_.y_m + d * std::sin(b);
        if (x >= bounds.x_min_m && x <= bounds.x_max_m && y >= bounds.y_min_m &&
            y <= bounds.y_max_m) {
          image_.at(i, j) = color;
        }
      }
    }
  }

  // The carpet (the largest region lying on the floor), then every standing
  // region of `world` as the perception module reads it: two or more regions
  // in one place are a beacon's parts, small round ones on the floor are
  // balls, the rest upright rectangles. Far objects first, so near ones hide
  // them.
  void drawWorld(const planning::WorldModel& world) {
    const planning::CandidateRegion* carpet = nullptr;
    for (const auto& r : world.regions) {
      if (r.z_m <= 1e-3 && (carpet == nullptr || r.area() > carpet->area())) carpet = &r;
    }
    if (carpet != nullptr) drawFloor(static_cast<vision::Label>(carpet->color), world.bounds);
    std::vector<const planning::CandidateRegion*> order;
    for (const auto& r : world.regions) {
      if (r.z_m > 1e-3) order.push_back(&r);
    }
    std::sort(order.begin(), order.end(), [&](const auto* a, const auto* b) {
      return distanceTo(a->x_m, a->y_m) > distanceTo(b->x_m, b->y_m);
    });
    for (const auto* r : order) {
      const auto label = static_cast<vision::Label>(r->color);
      const bool round = std::abs(r->width_m - r->height_m) < 1e-9 && r->width_m < 0.3 &&
                         std::abs(r->z_m - r->height_m / 2) < 1e-9;
      if (round) {
        drawBall(label, r->x_m, r->y_m, r->z_m, r->width_m);
      } else {
        drawUpright(label, r->x_m, r->y_m, r->z_m - r->height_m / 2, r->z_m + r->height_m / 2,
                    r->width_m);
      }
    }
  }

  // Pixels [x0, x1) x [y0, y1), clipped to the image.
  void drawPixels(vision::Label color, int x0, int y0, int x1, int y1) {
    for (int y = std::max(0, y0); y < std::min(y1, camera_.height_px); ++y) {
      for (int x = std::max(0, x0); x < std::min(x1, camera_.width_px); ++x)
        image_.at(x, y) = color;
    }
  }

  const vision::RegionExtractor& regions() {
    extractor_.extract(image_);
    return extractor_;
  }

  // The regions of the last regions() call, without extracting again.
  const vision::RegionExtractor& extractor() const { return extractor_; }
  const vision::LabelImage& image() const { return image_; }
  const hal::CameraPose& lens() const { return lens_; }
  const hal::CameraIntrinsics& camera() const { return camera_; }
  double column(double camera_bearing_rad) const {
    return camera_.width_px / 2.0 - focal_h_ * std::tan(camera_bearing_rad);
  }
  double rowOfElevation(double elevation_rad) const {
    return camera_.height_px / 2.0 - focal_v_ * std::tan(elevation_rad - lens_.tilt_rad);
  }
  double row(double z_m, double d_m) const {
    return rowOfElevation(std::atan2(z_m - lens_.height_m, d_m));
  }

 private:
  // Pixels whose centres lie in [x0, x1) x [y0, y1), or in its inscribed ellipse.
  void fill(vision::Label color, double x0, double x1, double y0, double y1, bool ellipse) {
    const double cx = 0.5 * (x0 + x1);
    const double cy = 0.5 * (y0 + y1);
    const double rx = 0.5 * (x1 - x0);
    const double ry = 0.5 * (y1 - y0);
    const int i0 = std::max(0, static_cast<int>(std::floor(x0)));
    const int i1 = std::min(camera_.width_px - 1, static_cast<int>(std::ceil(x1)));
    const int j0 = std::max(0, static_cast<int>(std::floor(y0)));
    const int j1 = std::min(camera_.height_px - 1, static_cast<int>(std::ceil(y1)));
    for (int j = j0; j <= j1; ++j) {
      const double py = j + 0.5;
      if (py < y0 || py >= y1) continue;
      for (int i = i0; i <= i1; ++i) {
        const double px = i + 0.5;
        if (px < x0 || px >= x1) continue;
        if (ellipse) {
          const double u = (px - cx) / rx;
          const double v = (py - cy) / ry;
          if (u * u + v * v > 1.0) continue;
        }
        image_.at(i, j) = color;
      }
    }
  }

  hal::CameraIntrinsics camera_;
  hal::Pose2D robot_;
  hal::CameraPose lens_;
  double focal_h_ = 0.0;
  double focal_v_ = 0.0;
  vision::LabelImage image_;
  vision::RegionExtractor extractor_;
};

// The pose at (x, y) from which the object at (tx, ty) is seen at `bearing_rad`.
inline hal::Pose2D facing(double x_m, double y_m, double tx_m, double ty_m,
                          double bearing_rad = 0.0) {
  return {x_m, y_m, hal::wrapAngle(std::atan2(ty_m - y_m, tx_m - x_m) - bearing_rad)};
}

}  // namespace autochroma::testing
