// The lens from the views of a chessboard: OpenCV's calibrateCamera (Zhang's
// planar method, then Levenberg-Marquardt on the reprojection error) over
// the views where the board was found. The result is robot.proto's
// Intrinsics: a pinhole (fx, fy, cx, cy) with Brown-Conrady distortion.
//
// k3 is held at 0 by default. The firmware rectifies with k1 and k2 only
// (hal/lens_distortion.hpp), and with k3 free the fit trades k1 and k2
// against it, leaving a k1, k2 pair that describes the lens worse on its own
// than the best two-term fit does. --k3 frees it for tools that use it.
#pragma once

#include <string>
#include <vector>

#include "base/expected.hpp"
#include "calibration/board.hpp"
#include "calibration/board_detection.hpp"

namespace autochroma::calibration {

struct CalibrationOptions {
  int min_views = 10;  // fewer leave the distortion poorly determined
  bool fit_k3 = false;
};

struct ViewFit {
  std::string file;
  double rms_px = 0.0;  // this view's reprojection error
};

struct CameraCalibration {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool k3_fitted = false;
  int width_px = 0;
  int height_px = 0;
  double rms_px = 0.0;              // over every corner of every view used
  std::vector<ViewFit> views;       // the views used, in order
  std::vector<std::string> missed;  // the images without the board
};

// Fails, saying how many views were usable and which files were not, with
// fewer than options.min_views; or when OpenCV's solver gives up.
base::Expected<CameraCalibration> calibrate(const Detections& detections, const BoardSpec& board,
                                            const CalibrationOptions& options);

}  // namespace autochroma::calibration
