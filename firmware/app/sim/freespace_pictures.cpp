#include "app/sim/freespace_pictures.hpp"

#include <algorithm>
#include <string>

#include "freespace/laser_labeler.hpp"
#include "hal/frame.hpp"
#include "vision/picture_labels.hpp"
#include "vision/picture_text.hpp"

namespace autochroma::app {

vision::RgbImage birdEyeRgb(const cv::Mat& ycbcr) {
  const hal::FrameView view{ycbcr.ptr<uint8_t>(), ycbcr.cols, ycbcr.rows, ycbcr.step, 0, 0};
  return vision::frameToRgb(view);
}

vision::RgbImage labelsRgb(const cv::Mat& labels, const cv::Mat& valid) {
  vision::RgbImage out(labels.cols, labels.rows);
  for (int y = 0; y < labels.rows; ++y) {
    for (int x = 0; x < labels.cols; ++x) {
      uint8_t* p = out.at(x, y);
      const uint8_t l = labels.at<uint8_t>(y, x);
      if (valid.at<uint8_t>(y, x) == 0) {
        p[0] = 230, p[1] = 200, p[2] = 0;
      } else if (l == freespace::kFree) {
        p[0] = p[1] = p[2] = 255;
      } else if (l == freespace::kObstacle) {
        p[0] = p[1] = p[2] = 0;
      } else {
        p[0] = p[1] = p[2] = 128;
      }
    }
  }
  return out;
}

vision::RgbImage overlayRgb(const cv::Mat& view, const cv::Mat& classes) {
  vision::RgbImage out = birdEyeRgb(view);
  for (int y = 0; y < classes.rows; ++y) {
    for (int x = 0; x < classes.cols; ++x) {
      uint8_t* p = out.at(x, y);
      const uint8_t c = classes.at<uint8_t>(y, x);
      const auto blend = [p](int r, int g, int b, float a) {
        p[0] = static_cast<uint8_t>(p[0] * (1 - a) + r * a);
        p[1] = static_cast<uint8_t>(p[1] * (1 - a) + g * a);
        p[2] = static_cast<uint8_t>(p[2] * (1 - a) + b * a);
      };
      if (c == freespace::kFree) blend(0, 255, 0, 0.5F);
      if (c == freespace::kObstacle) blend(255, 0, 0, 0.35F);
    }
  }
  return out;
}

vision::RgbImage stackRows(const std::vector<vision::RgbImage>& rows, int gap) {
  if (rows.empty()) return {};
  int width = 0, height = 0;
  for (const auto& r : rows) {
    width = std::max(width, r.width);
    height += r.height + gap;
  }
  vision::RgbImage out(width, height - gap);
  std::fill(out.rgb.begin(), out.rgb.end(), 255);  // white gaps
  int y0 = 0;
  for (const auto& r : rows) {
    for (int y = 0; y < r.height; ++y)
      std::copy_n(r.at(0, y), r.width * 3, out.at(0, y0 + y));
    y0 += r.height + gap;
  }
  return out;
}

vision::RgbImage testViewsPicture(const std::vector<freespace::LabelledView>& views,
                                  const freespace::FreeSpaceClassifier& classifier,
                                  const cv::Mat& valid, size_t count) {
  std::vector<vision::RgbImage> rows;
  cv::Mat classes;
  const size_t n = std::min(count, views.size());
  for (size_t k = 0; k < n; ++k) {
    const freespace::LabelledView& v = views[k * views.size() / n];
    const vision::RgbImage a = birdEyeRgb(v.view);
    const vision::RgbImage b = labelsRgb(v.labels, valid);
    vision::RgbImage c = a;
    if (classifier.trained()) {
      classifier.classify(v.view, valid, classes);
      c = overlayRgb(v.view, classes);
    }
    const vision::RgbImage d = v.truth.empty() ? b : labelsRgb(v.truth, valid);
    if (v.truth.empty()) {
      rows.push_back(vision::sideBySide({&a, &b, &c}));
      continue;
    }
    // Where the laser's labels are wrong: red says free on an obstacle, blue
    // says obstacle on the floor.
    vision::RgbImage e = labelsRgb(v.labels, valid);
    for (int y = 0; y < e.height; ++y) {
      for (int x = 0; x < e.width; ++x) {
        const uint8_t l = v.labels.at<uint8_t>(y, x), t = v.truth.at<uint8_t>(y, x);
        uint8_t* p = e.at(x, y);
        if (valid.at<uint8_t>(y, x) == 0 || l == freespace::kUnknown || t == freespace::kUnknown)
          continue;
        if (l == freespace::kFree && t == freespace::kObstacle) p[0] = 255, p[1] = p[2] = 0;
        if (l == freespace::kObstacle && t == freespace::kFree) p[0] = p[1] = 0, p[2] = 255;
      }
    }
    rows.push_back(vision::sideBySide({&a, &b, &c, &d, &e}));
  }
  if (rows.empty()) return {};
  // A heading over each column, in the one font of every picture.
  const int column_w = views[0].view.cols + 4;                 // sideBySide's gap
  const int scale = vision::textScaleForWidth(rows[0].width);  // as the page's
  vision::RgbImage heading(rows[0].width, vision::kLineAdvance * scale);
  std::fill(heading.rgb.begin(), heading.rgb.end(), 255);
  const bool truth = !views[0].truth.empty();
  const std::vector<std::string> names =
      truth ? std::vector<std::string>{"bird-eye view", "laser labels", "classified",
                                       "ground truth", "laser errors"}
            : std::vector<std::string>{"bird-eye view", "laser labels", "classified"};
  for (size_t i = 0; i < names.size(); ++i)
    vision::drawText(heading, static_cast<int>(i) * column_w + scale, scale, names[i],
                     vision::kLabelInk, scale);
  rows.insert(rows.begin(), std::move(heading));
  return stackRows(rows);
}

}  // namespace autochroma::app
