#include "perception/expected_pixels.hpp"

#include <algorithm>
#include <cmath>

#include "perception/occluders.hpp"
#include "planning/floor_geometry.hpp"
#include "planning/navigation.hpp"
#include "planning/pinhole.hpp"
#include "planning/target_pose.hpp"
#include "vision/label_image.hpp"

namespace autochroma::perception {
namespace {

// What one call gathers, kept between calls so that a frame allocates
// nothing once the buffers have grown (a robot calls this every frame).
struct Scratch {
  std::vector<std::vector<vision::Color3>> by_color;
  std::vector<int> objects;
  vision::LabelImage hidden;  // occluders.hpp's marks, read inside one box at a time
  std::vector<planning::ExpectedView> views;  // of every region, this frame
  // Of this call's world, rebuilt each call into the kept buffers (a few
  // microseconds): keyed by the world's address, a world freed and another
  // built at the same address (an experiment's thread running trial after
  // trial) kept the last world's occluders and paint.
  std::vector<planning::CandidateRegion> floor_paint;
  std::vector<planning::Obstacle> occluders;
};

Scratch& scratch() {
  static thread_local Scratch s;
  return s;
}

// Every `stride`-th pixel of `box` each way, from the middle of the first
// stride: at most about `max_pixels` are looked at, however large the box.
int strideFor(const planning::ImageBox& box, size_t max_pixels) {
  const double per_pixel = static_cast<double>(box.area()) / static_cast<double>(max_pixels);
  return std::max(1, static_cast<int>(std::ceil(std::sqrt(std::max(per_pixel, 1.0)))));
}

void push(const hal::FrameView& frame, int x, int y, std::vector<vision::Color3>& out) {
  const uint8_t* px = frame.row(y) + 3 * static_cast<size_t>(x);
  out.push_back({{px[0], px[1], px[2]}});
}

// The central part of an object's inner box that stays on it when the pose
// is off by `error_m` and `error_rad`: the central `shrink` share of it, and
// across no nearer its sides than the shift those errors make at its range.
planning::ImageBox trustedBox(const planning::ImageBox& inner, const planning::ExpectedView& view,
                              double focal_px, double error_m, const ExpectedPixelParams& p) {
  const double w = inner.x1 - inner.x0;
  const double h = inner.y1 - inner.y0;
  const double shift_px = focal_px * (p.pose_error_rad + error_m / std::max(view.distance_m, 0.1));
  const double half_w = std::min(0.5 * p.shrink * w, 0.5 * w - shift_px);
  const double half_h = 0.5 * p.shrink * h;
  if (half_w <= 0 || half_h <= 0) return {};
  const double cx = 0.5 * (inner.x0 + inner.x1);
  const double cy = 0.5 * (inner.y0 + inner.y1);
  return {static_cast<int>(std::ceil(cx - half_w)), static_cast<int>(std::ceil(cy - half_h)),
          static_cast<int>(std::floor(cx + half_w)), static_cast<int>(std::floor(cy + half_h))};
}

// Mostly in view along each axis, or filling half the image along it (a
// wall from nearby is taller than the image): candidate_tracker.cpp's test.
bool wellInView(const planning::ImageBox& inner, const planning::ExpectedView& view,
                const hal::CameraIntrinsics& camera, double fraction) {
  const auto in_view = [fraction](int shown, double full, int image) {
    return shown >= fraction * std::min<double>(full, image) || 2 * shown >= image;
  };
  const double full_height = view.has_inner ? view.inner_full_height_px : view.height_px;
  return in_view(inner.x1 - inner.x0, view.sampleWidthPx(), camera.width_px) &&
         in_view(inner.y1 - inner.y0, full_height, camera.height_px);
}

struct Seen {
  const planning::WorldModel& world;
  const hal::Pose2D& pose;
  const hal::CameraIntrinsics& camera;
  const hal::CameraPose& lens;
  const hal::FrameView& frame;
  const ExpectedPixelParams& params;
  double error_m;
};

// Whether any standing object of another colour stands nearer than `r`:
// only then can occluders.hpp hide anything of it (it looks again, exactly).
bool mayBeHidden(const planning::CandidateRegion& r, const planning::ExpectedView& view,
                 const planning::WorldModel& world, const Scratch& s) {
  for (size_t k = 0; k < world.regions.size(); ++k) {
    const planning::CandidateRegion& o = world.regions[k];
    if (!o.on_floor && !o.face && o.color != r.color && s.views[k].visible &&
        s.views[k].distance_m < view.distance_m) {
      return true;
    }
  }
  return false;
}

void objectPixels(const planning::CandidateRegion& r, const planning::ExpectedView& view,
                  const Seen& seen, Scratch& s, std::vector<vision::Color3>& out) {
  const ExpectedPixelParams& p = seen.params;
  if (view.distance_m > p.max_distance_m) return;
  const planning::ImageBox inner = planning::innerBox(view, seen.camera);
  if (inner.empty() || !wellInView(inner, view, seen.camera, p.min_in_view_fraction)) return;
  const double focal = planning::PinholeCamera(seen.camera).focalHorizontalPx();
  const planning::ImageBox box = trustedBox(inner, view, focal, seen.error_m, p);
  if (box.area() < p.min_box_px) return;
  // What stands before it: marked in the scratch image, read inside the box.
  for (int y = box.y0; y < box.y1; ++y)
    std::fill(s.hidden.row(y) + box.x0, s.hidden.row(y) + box.x1, vision::kUnlabeled);
  if (mayBeHidden(r, view, seen.world, s)) {
    hideObjectsBefore(seen.world, r, view, seen.pose, seen.camera, seen.lens, p.occluder_margin_m,
                      p.occluder_grow, s.hidden);
  }
  const int stride = strideFor(box, p.max_pixels_per_color);
  for (int y = box.y0 + stride / 2; y < box.y1; y += stride) {
    for (int x = box.x0 + stride / 2; x < box.x1; x += stride) {
      if (s.hidden.at(x, y) != kHidden) push(seen.frame, x, y, out);
    }
  }
}

void floorPixels(const planning::CandidateRegion& r, const planning::ExpectedView& view,
                 const Seen& seen, const Scratch& s, std::vector<vision::Color3>& out) {
  const ExpectedPixelParams& p = seen.params;
  const planning::ImageBox box = planning::clippedBox(view, seen.camera);
  if (box.empty()) return;
  const int stride = strideFor(box, std::max<size_t>(p.max_floor_probes, 1));
  const double reach2 = p.max_distance_m * p.max_distance_m;
  for (int y = box.y0 + stride / 2; y < box.y1; y += stride) {
    for (int x = box.x0 + stride / 2; x < box.x1; x += stride) {
      // Far floor moves most with the heading's error.
      const auto point = planning::floorPointAt(x, y, seen.pose, seen.camera, seen.lens);
      if (!point ||
          std::pow(point->x_m - seen.pose.x_m, 2) + std::pow(point->y_m - seen.pose.y_m, 2) >
              reach2) {
        continue;
      }
      if (planning::showsFloorRegion(x, y, r, s.floor_paint, s.occluders, seen.pose, seen.camera,
                                     seen.lens, std::max(p.floor_margin_m, seen.error_m))) {
        push(seen.frame, x, y, out);
      }
    }
  }
}

}  // namespace

void expectedPixels(const planning::WorldModel& world, const hal::Pose2D& pose,
                    double pose_spread_m, const hal::CameraIntrinsics& camera,
                    const hal::CameraPose& lens, const hal::FrameView& frame,
                    const ExpectedPixelParams& params, std::vector<ColorEvidence>& out) {
  out.clear();
  if (pose_spread_m > params.max_pose_spread_m) return;
  if (frame.data == nullptr || frame.width_px != camera.width_px ||
      frame.height_px != camera.height_px || params.max_pixels_per_color == 0) {
    return;
  }
  Scratch& s = scratch();
  const size_t colors = world.colors.size();
  s.by_color.resize(colors);
  for (auto& v : s.by_color)
    v.clear();
  s.objects.assign(colors, 0);
  s.hidden.resize(camera.width_px, camera.height_px);
  s.floor_paint = world.markings;
  for (const planning::CandidateRegion& r : world.regions) {
    if (r.on_floor) s.floor_paint.push_back(r);
  }
  s.occluders = planning::occludersOf(world);
  s.views.clear();
  for (const planning::CandidateRegion& r : world.regions)
    s.views.push_back(planning::expectedView(r, pose, camera, lens));
  const Seen seen{
      world, pose, camera, lens, frame, params, std::max(pose_spread_m, params.pose_error_m)};

  for (size_t k = 0; k < world.regions.size(); ++k) {
    const planning::CandidateRegion& r = world.regions[k];
    const planning::ExpectedView& view = s.views[k];
    if (!view.visible || r.color < 0 || static_cast<size_t>(r.color) >= colors) continue;
    std::vector<vision::Color3>& pixels = s.by_color[static_cast<size_t>(r.color)];
    const size_t before = pixels.size();
    if (r.on_floor) {
      floorPixels(r, view, seen, s, pixels);
    } else {
      objectPixels(r, view, seen, s, pixels);
    }
    if (pixels.size() > before) ++s.objects[static_cast<size_t>(r.color)];
  }

  for (size_t c = 0; c < colors; ++c) {
    const std::vector<vision::Color3>& pixels = s.by_color[c];
    if (pixels.empty()) continue;
    ColorEvidence& e = out.emplace_back();
    e.color = static_cast<int>(c);
    e.objects = s.objects[c];
    // Evenly spaced over the objects' pixels: every object keeps its share.
    const size_t keep = std::min(pixels.size(), params.max_pixels_per_color);
    e.pixels.reserve(keep);
    for (size_t k = 0; k < keep; ++k)
      e.pixels.push_back(pixels[k * pixels.size() / keep]);
  }
}

}  // namespace autochroma::perception
