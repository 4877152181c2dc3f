// Pictures of a free-space run (seed 001, figure 3): the bird-eye view, the
// laser's labels, the classifier's verdict over the view, and ground truth.
#pragma once

#include <opencv2/core.hpp>

#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"
#include "vision/visualize.hpp"

namespace autochroma::app {

// A YCbCr bird-eye view (CV_8UC3) as RGB.
vision::RgbImage birdEyeRgb(const cv::Mat& ycbcr);
// Labels as the paper draws them: free white, obstacle black, unknown grey,
// and the robot's own pixels (outside `valid`) yellow.
vision::RgbImage labelsRgb(const cv::Mat& labels, const cv::Mat& valid);
// The view tinted green where the classifier says free and red where it says
// obstacle.
vision::RgbImage overlayRgb(const cv::Mat& view, const cv::Mat& classes);
// Rows of test views: bird-eye | laser labels | classified | ground truth.
vision::RgbImage testViewsPicture(const std::vector<freespace::LabelledView>& views,
                                  const freespace::FreeSpaceClassifier& classifier,
                                  const cv::Mat& valid, size_t count);
// Stacks images in a column with a gap.
vision::RgbImage stackRows(const std::vector<vision::RgbImage>& rows, int gap = 4);

}  // namespace autochroma::app
