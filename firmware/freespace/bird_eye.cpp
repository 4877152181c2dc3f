#include "freespace/bird_eye.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace autochroma::freespace {

OmniOffset nayarProjection(double x_be, double y_be, double z, double h) {
  const double theta = std::acos(z / std::sqrt(x_be * x_be + y_be * y_be + z * z));  // (1)
  const double phi = std::atan2(y_be, x_be);  // (2), in the right quadrant
  const double rho = h / (1.0 + std::cos(theta));
  return {rho * std::sin(theta) * std::cos(phi), rho * std::sin(theta) * std::sin(phi)};  // (3)
}

BirdEyeView::BirdEyeView(const hal::OmniIntrinsics& omni, const BirdEyeParams& params)
    : omni_(omni), params_(params) {
  z_px_ = omni_.viewpoint_height_m / params_.metres_per_px;
  const int n = params_.size_px;
  cv::Mat map_x(n, n, CV_32FC1);
  cv::Mat map_y(n, n, CV_32FC1);
  valid_ = cv::Mat::zeros(n, n, CV_8UC1);
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      double x_m = 0, y_m = 0;
      groundOfPixel(col, row, x_m, y_m);
      double u = 0, v = 0;
      omniOfGround(x_m, y_m, u, v);
      // OpenCV's maps address pixel centres at integers.
      map_x.at<float>(row, col) = static_cast<float>(u - 0.5);
      map_y.at<float>(row, col) = static_cast<float>(v - 0.5);
      const double r = std::hypot(u - omni_.center_x_px, v - omni_.center_y_px);
      const bool inside = u >= 0 && v >= 0 && u < omni_.width_px && v < omni_.height_px;
      valid_.at<uint8_t>(row, col) =
          inside && r < omni_.rim_radius_px && r > omni_.body_mask_radius_px ? 1 : 0;
    }
  }
  cv::convertMaps(map_x, map_y, map_fixed_, map_frac_, CV_16SC2);
  map_nearest_x_ = map_x.clone();
  map_nearest_y_ = map_y.clone();
}

void BirdEyeView::groundOfPixel(int col, int row, double& x_m, double& y_m) const {
  const double half = params_.size_px / 2.0;
  x_m = (half - (row + 0.5)) * params_.metres_per_px;
  y_m = (half - (col + 0.5)) * params_.metres_per_px;
}

void BirdEyeView::pixelOfGround(double x_m, double y_m, double& col, double& row) const {
  const double half = params_.size_px / 2.0;
  row = half - x_m / params_.metres_per_px;
  col = half - y_m / params_.metres_per_px;
}

void BirdEyeView::omniOfGround(double x_m, double y_m, double& u, double& v) const {
  const OmniOffset o = nayarProjection(x_m / params_.metres_per_px, y_m / params_.metres_per_px,
                                       z_px_, omni_.horizon_radius_px);
  u = omni_.center_x_px - o.y_omni;
  v = omni_.center_y_px - o.x_omni;
}

void BirdEyeView::remap(const hal::Frame& omni, cv::Mat& view, Interpolation interpolation) const {
  // A view of the frame's bytes, not a copy: remap only reads it.
  const cv::Mat src(omni.height_px, omni.width_px, CV_8UC3,
                    const_cast<uint8_t*>(omni.pixels.data()), omni.strideBytes());
  if (interpolation == Interpolation::kNearest)
    cv::remap(src, view, map_fixed_, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
  else
    cv::remap(src, view, map_fixed_, map_frac_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

void BirdEyeView::remapLabels(const cv::Mat& omni_labels, cv::Mat& view_labels,
                              uint8_t outside) const {
  cv::remap(omni_labels, view_labels, map_nearest_x_, map_nearest_y_, cv::INTER_NEAREST,
            cv::BORDER_CONSTANT, cv::Scalar(outside));
}

}  // namespace autochroma::freespace
