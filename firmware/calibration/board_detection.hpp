// Finding the chessboard in each calibration image: OpenCV's
// findChessboardCorners, refined to a fraction of a pixel by cornerSubPix,
// on the image as the sensor saw it (EXIF orientation ignored, since the
// robot's frames have none).
#pragma once

#include <string>
#include <vector>

#include "base/expected.hpp"
#include "calibration/board.hpp"

namespace autochroma::calibration {

struct ImagePoint {
  float x = 0.0F;
  float y = 0.0F;
};

struct ViewDetection {
  std::string file;
  bool found = false;
  // The inner corners row by row from the board's first, in pixels.
  std::vector<ImagePoint> corners;
};

struct Detections {
  int width_px = 0;  // every image's size
  int height_px = 0;
  std::vector<ViewDetection> views;  // in the files' order

  int found() const;
  std::vector<std::string> missed() const;  // the files without the board
};

// Reads every file and looks for the board. An unreadable file, or one of
// another size than the first, is an error naming it; a file without the
// board is a view with found = false.
base::Expected<Detections> detectBoards(const std::vector<std::string>& files,
                                        const BoardSpec& board);

// The view's image with its corners drawn (OpenCV's coloured rows), as a PNG
// written atomically at `path`.
base::Status writeCornersPicture(const ViewDetection& view, const BoardSpec& board,
                                 const std::string& path);

}  // namespace autochroma::calibration
