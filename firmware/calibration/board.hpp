// The calibration target: a planar chessboard, named by its inner corners
// (where four squares meet) as OpenCV counts them. A board of 10 x 7 squares
// has 9 x 6 inner corners: `--board 9x6`.
#pragma once

#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::calibration {

struct BoardSpec {
  int columns = 0;  // inner corners along a row
  int rows = 0;     // inner corners along a column
  double square_mm = 0.0;

  int corners() const { return columns * rows; }
  std::string text() const;  // "9x6"
};

// "9x6" (also "9X6"); each count 2..64. The error quotes the text and says
// what a board text is.
base::Expected<BoardSpec> parseBoard(const std::string& text, double square_mm);

// The image files of a calibration directory (.png, .jpg, .jpeg, .bmp, .ppm,
// .pgm, .tif, .tiff), sorted by name; the error names the directory.
base::Expected<std::vector<std::string>> calibrationImages(const std::string& dir);

}  // namespace autochroma::calibration
