// The bird-eye view (seed 001, section 2.1.1): the omnidirectional image
// resampled onto the ground plane, so that distances on the floor become
// distances in pixels and a colour classifier sees the floor undistorted.
//
// A bird-eye pixel lies on a projection plane z pixels below the mirror's
// effective viewpoint; eqs. 1-3 (Nayar's parabolic mirror) give the omni pixel
// that sees it:
//   theta = arccos(z / sqrt(x_be^2 + y_be^2 + z^2))              (1)
//   phi = arctan(y_be / x_be),  rho = h / (1 + cos(theta))       (2)
//   x_omni = rho sin(theta) cos(phi),  y_omni = rho sin(theta) sin(phi)   (3)
// with h the radius of the 90-degree circle. The plane's scale is the
// viewpoint height over z: one bird-eye pixel is `metres_per_px` of floor.
// The mapping is computed once into a remap table, so a view costs one
// cv::remap.
//
// Orientation: like the omni image (hal/omni_camera.hpp), forward is up the
// view and left is left; the robot's mirror axis is at the view's centre.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "hal/frame.hpp"
#include "hal/omni_camera.hpp"

namespace autochroma::freespace {

struct BirdEyeParams {
  int size_px = 500;             // the view is square
  double metres_per_px = 0.016;  // 500 px: 8 m of floor across
};

// Where eqs. 1-3 put bird-eye offset (x_be forward, y_be left, in pixels of the
// projection plane at distance z) in the omni image, relative to its centre
// (x_omni forward, y_omni left). Exposed for tests.
struct OmniOffset {
  double x_omni = 0.0;
  double y_omni = 0.0;
};
OmniOffset nayarProjection(double x_be, double y_be, double z, double h);

class BirdEyeView {
 public:
  BirdEyeView(const hal::OmniIntrinsics& omni, const BirdEyeParams& params);

  int size() const { return params_.size_px; }
  double metresPerPixel() const { return params_.metres_per_px; }
  const hal::OmniIntrinsics& omni() const { return omni_; }

  // The floor point (robot frame, metres) at the centre of bird-eye pixel (col, row).
  void groundOfPixel(int col, int row, double& x_m, double& y_m) const;
  // The bird-eye pixel coordinates (continuous) of a floor point in the robot frame.
  void pixelOfGround(double x_m, double y_m, double& col, double& row) const;
  // The omni image coordinates (continuous, pixel centres at +0.5) that a floor
  // point in the robot frame maps to through eqs. 1-3.
  void omniOfGround(double x_m, double y_m, double& u, double& v) const;

  // Resamples an omni frame (YCbCr) into the bird-eye view (CV_8UC3, YCbCr).
  // Bilinear by default, as the omni image is coarser than the view far from
  // the robot (what training sees); nearest is about 3x cheaper, for a robot
  // that only classifies.
  enum class Interpolation : uint8_t { kBilinear, kNearest };
  void remap(const hal::Frame& omni, cv::Mat& view,
             Interpolation interpolation = Interpolation::kBilinear) const;
  // Nearest neighbour, for per-pixel labels (CV_8UC1 in, CV_8UC1 out).
  void remapLabels(const cv::Mat& omni_labels, cv::Mat& view_labels, uint8_t outside) const;

  // 1 where the view sees the floor through the mirror: inside the rim and
  // outside the robot's own body (seed 001: the robot's pixels are never used).
  const cv::Mat& validMask() const { return valid_; }

 private:
  hal::OmniIntrinsics omni_;
  BirdEyeParams params_;
  double z_px_ = 1.0;  // the projection plane's distance below the viewpoint, in view pixels
  cv::Mat map_fixed_, map_frac_;  // cv::convertMaps of the float table, for speed
  cv::Mat map_nearest_x_, map_nearest_y_;
  cv::Mat valid_;
};

}  // namespace autochroma::freespace
