#include "freespace/laser_labeler.hpp"

#include <cmath>
#include <numbers>

namespace autochroma::freespace {

void labelBirdEye(const BirdEyeView& view, const OccupancyGrid& grid, const hal::Pose2D& camera,
                  cv::Mat& labels) {
  const int n = view.size();
  labels.create(n, n, CV_8UC1);
  labels.setTo(kUnknown);
  const cv::Mat& valid = view.validMask();
  const double c = std::cos(camera.theta_rad);
  const double s = std::sin(camera.theta_rad);
  // March outward along enough rays that neighbouring rays are under a pixel
  // apart at the view's edge; once a ray meets an occupied cell it stays
  // behind the obstacle.
  const double half = n / 2.0;
  const int rays = static_cast<int>(std::ceil(2.0 * std::numbers::pi * half * std::numbers::sqrt2));
  const double step_px = 0.5;
  const double mpp = view.metresPerPixel();
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * std::numbers::pi * k / rays;  // robot frame, from forward
    const double ca = std::cos(a);
    const double sa = std::sin(a);
    bool behind = false;
    for (double r = 0.0; r < half * std::numbers::sqrt2; r += step_px) {
      const double x = r * ca * mpp;  // forward
      const double y = r * sa * mpp;  // left
      double colf = 0, rowf = 0;
      view.pixelOfGround(x, y, colf, rowf);
      const int col = static_cast<int>(std::floor(colf));
      const int row = static_cast<int>(std::floor(rowf));
      if (col < 0 || row < 0 || col >= n || row >= n) break;
      const Cell cell = grid.cell(camera.x_m + c * x - s * y, camera.y_m + s * x + c * y);
      if (cell == Cell::kOccupied) behind = true;
      if (valid.at<uint8_t>(row, col) == 0) continue;
      uint8_t& out = labels.at<uint8_t>(row, col);
      if (behind || cell == Cell::kOccupied)
        out = kObstacle;
      else if (cell == Cell::kFree && out == kUnknown)
        out = kFree;
    }
  }
}

}  // namespace autochroma::freespace
