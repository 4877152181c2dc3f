#include "app/sim/plot_canvas.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace autochroma::app {

void plotText(cv::Mat& img, const std::string& s, int x, int y, double scale) {
  cv::putText(img, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, {20, 20, 20}, 1, cv::LINE_AA);
}

vision::RgbImage toRgbImage(const cv::Mat& img) {
  vision::RgbImage out(img.cols, img.rows);
  for (int y = 0; y < img.rows; ++y)
    std::copy_n(img.ptr<uint8_t>(y), img.cols * 3, out.at(0, y));
  return out;
}

}  // namespace autochroma::app
