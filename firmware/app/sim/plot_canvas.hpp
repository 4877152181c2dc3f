// What the lab's PNG plots share: OpenCV text in the plots' one style, and
// the cv::Mat (RGB order) turned into the image writer's RgbImage.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "vision/visualize.hpp"

namespace autochroma::app {

void plotText(cv::Mat& img, const std::string& s, int x, int y, double scale = 0.4);
vision::RgbImage toRgbImage(const cv::Mat& img);

}  // namespace autochroma::app
