#include "calibration/board_detection.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "base/atomic_file.hpp"
#include "opencv_io/opencv_io.hpp"
#include "vision/picture_labels.hpp"
#include "vision/png_encoder.hpp"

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

// Through the OpenCV I/O plugin, as a Mat calib3d can take (a copy, so
// that the Mat owns its pixels).
cv::Mat readImage(const std::string& file, opencv_io::ReadMode mode, std::string* problem) {
  const auto image = opencv_io::read(file, mode);
  if (!image) {
    *problem = image.error();
    return {};
  }
  const opencv_io::Image& i = image.value();
  if (i.bytes_per_channel != 1) {
    *problem = file + ": not an 8-bit image";
    return {};
  }
  const cv::Mat view(i.height, i.width, CV_8UC(i.channels), const_cast<uint8_t*>(i.pixels.data()));
  return view.clone();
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
    const cv::Mat grey = readImage(file, opencv_io::ReadMode::kGray, &problem);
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
  cv::Mat image = readImage(view.file, opencv_io::ReadMode::kColor, &problem);
  if (image.empty()) return base::Error{problem};
  std::vector<cv::Point2f> corners;
  for (const ImagePoint& p : view.corners)
    corners.emplace_back(p.x, p.y);
  cv::Mat rgb;
  try {
    cv::drawChessboardCorners(image, cv::Size(board.columns, board.rows), corners, view.found);
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  } catch (const cv::Exception& e) {
    return base::Error{path + ": cannot draw the corners: " + e.what()};
  }
  vision::RgbImage data(rgb.cols, rgb.rows);
  for (int y = 0; y < rgb.rows; ++y)
    std::copy_n(rgb.ptr<uint8_t>(y), static_cast<size_t>(rgb.cols) * 3, data.at(0, y));
  vision::PictureLabels labels;
  labels.title = std::filesystem::path(view.file).filename().string() + ": " +
                 (view.found ? "the " + board.text() + " inner corners found"
                             : "board " + board.text() + " not found");
  labels.notes = {"corners drawn row by row from the board's first, in OpenCV's colours"};
  const vision::RgbImage page = vision::labelled(data, labels);
  const auto png = vision::encodePng(page.width, page.height, vision::PngColor::kRgb, page.rgb);
  if (!png) return base::Error{path + ": " + png.error()};
  return base::writeFileAtomically(path, png.value());
}

}  // namespace autochroma::calibration
