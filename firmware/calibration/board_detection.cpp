#include "calibration/board_detection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "base/atomic_file.hpp"

namespace autochroma::calibration {
namespace {

std::string sizeText(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The refinement window's half side: large enough to hold the corner's
// edges, small enough to keep the neighbouring corners out (their edges
// would pull the estimate), from the closest two neighbours found.
int refinementHalfWindow(const std::vector<cv::Point2f>& corners, const BoardSpec& board) {
  double closest = std::numeric_limits<double>::max();
  for (int r = 0; r < board.rows; ++r) {
    for (int c = 0; c < board.columns; ++c) {
      const cv::Point2f& p = corners[static_cast<size_t>(r * board.columns + c)];
      if (c + 1 < board.columns)
        closest = std::min(closest,
                           cv::norm(p - corners[static_cast<size_t>(r * board.columns + c + 1)]));
      if (r + 1 < board.rows)
        closest = std::min(closest,
                           cv::norm(p - corners[static_cast<size_t>((r + 1) * board.columns + c)]));
    }
  }
  return std::clamp(static_cast<int>(closest * 0.4), 2, 11);
}

cv::Mat readImage(const std::string& file, int flags, std::string* problem) {
  cv::Mat image;
  try {
    image = cv::imread(file, flags | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    *problem = file + ": cannot decode it: " + e.what();
    return {};
  }
  if (image.empty()) *problem = file + ": not an image OpenCV can decode (or unreadable)";
  return image;
}

}  // namespace

int Detections::found() const {
  return static_cast<int>(
      std::count_if(views.begin(), views.end(), [](const ViewDetection& v) { return v.found; }));
}

std::vector<std::string> Detections::missed() const {
  std::vector<std::string> files;
  for (const ViewDetection& v : views) {
    if (!v.found) files.push_back(v.file);
  }
  return files;
}

base::Expected<Detections> detectBoards(const std::vector<std::string>& files,
                                        const BoardSpec& board) {
  Detections out;
  const cv::Size pattern(board.columns, board.rows);
  for (const std::string& file : files) {
    std::string problem;
    const cv::Mat grey = readImage(file, cv::IMREAD_GRAYSCALE, &problem);
    if (grey.empty()) return base::Error{problem};
    if (out.views.empty()) {
      out.width_px = grey.cols;
      out.height_px = grey.rows;
    } else if (grey.cols != out.width_px || grey.rows != out.height_px) {
      return base::Error{file + ": " + sizeText(grey.cols, grey.rows) + ", but " +
                         out.views.front().file + " is " + sizeText(out.width_px, out.height_px) +
                         ": calibrate from images of one size (the camera's)"};
    }
    ViewDetection view;
    view.file = file;
    std::vector<cv::Point2f> corners;
    try {
      view.found = cv::findChessboardCorners(
          grey, pattern, corners,
          cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
      if (view.found) {
        const int half = refinementHalfWindow(corners, board);
        cv::cornerSubPix(
            grey, corners, cv::Size(half, half), cv::Size(-1, -1),
            cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 0.001));
      }
    } catch (const cv::Exception& e) {
      return base::Error{file + ": the corner search failed: " + e.what()};
    }
    if (view.found) {
      for (const cv::Point2f& p : corners)
        view.corners.push_back({p.x, p.y});
    }
    out.views.push_back(std::move(view));
  }
  return out;
}

base::Status writeCornersPicture(const ViewDetection& view, const BoardSpec& board,
                                 const std::string& path) {
  std::string problem;
  cv::Mat image = readImage(view.file, cv::IMREAD_COLOR, &problem);
  if (image.empty()) return base::Error{problem};
  std::vector<cv::Point2f> corners;
  for (const ImagePoint& p : view.corners)
    corners.emplace_back(p.x, p.y);
  std::vector<uint8_t> png;
  try {
    cv::drawChessboardCorners(image, cv::Size(board.columns, board.rows), corners, view.found);
    if (!cv::imencode(".png", image, png)) return base::Error{path + ": PNG encoding failed"};
  } catch (const cv::Exception& e) {
    return base::Error{path + ": cannot draw the corners: " + e.what()};
  }
  return base::writeFileAtomically(path, png);
}

}  // namespace autochroma::calibration
