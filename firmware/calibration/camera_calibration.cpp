#include "calibration/camera_calibration.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace autochroma::calibration {
namespace {

std::vector<cv::Point3f> boardPoints(const BoardSpec& board) {
  std::vector<cv::Point3f> points;
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.columns; ++c) {
      points.emplace_back(static_cast<float>(c * board.square_mm),
                          static_cast<float>(r * board.square_mm), 0.0F);
    }
  }
  return points;
}

std::string listOf(const std::vector<std::string>& files) {
  std::string text;
  for (size_t i = 0; i < files.size(); ++i) {
    if (i == 8) return text + ", and " + std::to_string(files.size() - i) + " more";
    text += (i == 0 ? "" : ", ") + files[i];
  }
  return text;
}

}  // namespace

base::Expected<CameraCalibration> calibrate(const Detections& detections, const BoardSpec& board,
                                            const CalibrationOptions& options) {
  const int found = detections.found();
  const std::vector<std::string> missed = detections.missed();
  const int total = static_cast<int>(detections.views.size());
  if (found < options.min_views) {
    std::string text = found == 0 ? "no image of " + std::to_string(total) + " shows"
                                  : "only " + std::to_string(found) + " of " +
                                        std::to_string(total) + " images show";
    text += " the " + board.text() + " board (at least " + std::to_string(options.min_views) +
            " needed";
    if (found == 0) text += "; --board counts inner corners: a board of 10 x 7 squares is 9x6";
    text += ")";
    if (!missed.empty()) text += "; not found in " + listOf(missed);
    return base::Error{text};
  }

  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  CameraCalibration out;
  for (const ViewDetection& v : detections.views) {
    if (!v.found) continue;
    object_points.push_back(boardPoints(board));
    std::vector<cv::Point2f>& points = image_points.emplace_back();
    for (const ImagePoint& p : v.corners)
      points.emplace_back(p.x, p.y);
    out.views.push_back({v.file, 0.0});
  }
  cv::Mat camera_matrix;
  cv::Mat distortion;
  std::vector<cv::Mat> rotations;
  std::vector<cv::Mat> translations;
  const cv::Size size(detections.width_px, detections.height_px);
  try {
    out.rms_px =
        cv::calibrateCamera(object_points, image_points, size, camera_matrix, distortion, rotations,
                            translations, options.fit_k3 ? 0 : cv::CALIB_FIX_K3);
  } catch (const cv::Exception& e) {
    return base::Error{std::string("OpenCV's calibrateCamera failed: ") + e.what()};
  }
  if (!std::isfinite(out.rms_px) || camera_matrix.empty() || distortion.total() < 5)
    return base::Error{"OpenCV's calibrateCamera found no solution (the views may be too alike)"};

  out.fx = camera_matrix.at<double>(0, 0);
  out.fy = camera_matrix.at<double>(1, 1);
  out.cx = camera_matrix.at<double>(0, 2);
  out.cy = camera_matrix.at<double>(1, 2);
  const double* d = distortion.ptr<double>();
  out.k1 = d[0];
  out.k2 = d[1];
  out.p1 = d[2];
  out.p2 = d[3];
  out.k3 = d[4];
  out.k3_fitted = options.fit_k3;
  out.width_px = detections.width_px;
  out.height_px = detections.height_px;
  out.missed = missed;
  for (size_t i = 0; i < out.views.size(); ++i) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[i], rotations[i], translations[i], camera_matrix, distortion,
                      projected);
    double sum = 0.0;
    for (size_t k = 0; k < projected.size(); ++k) {
      const cv::Point2f e = projected[k] - image_points[i][k];
      sum += static_cast<double>(e.dot(e));
    }
    out.views[i].rms_px = std::sqrt(sum / static_cast<double>(projected.size()));
  }
  return out;
}

}  // namespace autochroma::calibration
