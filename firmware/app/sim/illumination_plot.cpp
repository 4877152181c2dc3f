#include "app/sim/illumination_plot.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "app/sim/plot_canvas.hpp"
#include "app/sim/run_report.hpp"

namespace autochroma::app {
namespace {

constexpr int kLeft = 56, kRight = 150, kTop = 26, kPlotH = 170, kGap = 44, kPlotW = 560;
constexpr double kLowPct = 0.0;  // the y axis runs from here to 100 %

// RGB order: the image is RGB.
const cv::Scalar kCurrent{30, 90, 200};
const cv::Scalar kFrozen{210, 60, 40};
const cv::Scalar kTruth{40, 150, 60};
const cv::Scalar kGrid{225, 225, 225};
const cv::Scalar kMark{120, 120, 120};

void drawPanel(cv::Mat& img, int top, const IlluminationTrial& t) {
  const double t0 = t.change_s - 30.0;
  const double t1 = std::max(t.end_s, t0 + 1.0);
  const auto px = [&](double s) {
    return kLeft + static_cast<int>(std::lround((s - t0) / (t1 - t0) * kPlotW));
  };
  const auto py = [&](double acc) {
    const double pct = std::clamp(100.0 * acc, kLowPct, 100.0);
    return top + static_cast<int>(std::lround((100.0 - pct) / (100.0 - kLowPct) * kPlotH));
  };
  for (int pct = 0; pct <= 100; pct += 20) {
    const int y = py(pct / 100.0);
    cv::line(img, {kLeft, y}, {kLeft + kPlotW, y}, kGrid, 1);
    plotText(img, std::to_string(pct) + "%", 8, y + 4, 0.35);
  }
  for (double s = 0; t.change_s + s <= t1; s += 60.0) {
    const int x = px(t.change_s + s);
    plotText(img, fmt("%.0f", s), x - 8, top + kPlotH + 14, 0.35);
  }
  plotText(img, "robot seconds since the change began", kLeft + kPlotW / 2 - 120, top + kPlotH + 30,
           0.38);
  plotText(img, t.job.label + " (seed " + std::to_string(t.job.seed) + ")", kLeft, top - 8, 0.45);
  cv::line(img, {px(t.change_s), top}, {px(t.change_s), top + kPlotH}, kMark, 1);
  if (t.change_end_s > t.change_s + 0.5)
    cv::line(img, {px(t.change_end_s), top}, {px(t.change_end_s), top + kPlotH}, kMark, 1);
  const int gt_y = py(t.gt_after);
  cv::line(img, {kLeft, gt_y}, {kLeft + kPlotW, gt_y}, kTruth, 1, cv::LINE_AA);
  const int bar_y = py(0.97 * t.gt_after);
  for (int x = kLeft; x < kLeft + kPlotW; x += 8)
    cv::line(img, {x, bar_y}, {x + 4, bar_y}, kTruth, 1);
  const auto series = [&](auto value, const cv::Scalar& colour) {
    cv::Point last{-1, -1};
    for (const AccuracySample& s : t.accuracy) {
      if (s.t_s < t0) continue;
      const cv::Point p{px(s.t_s), py(value(s))};
      if (last.x >= 0) cv::line(img, last, p, colour, 2, cv::LINE_AA);
      last = p;
    }
  };
  series([](const AccuracySample& s) { return s.frozen; }, kFrozen);
  series([](const AccuracySample& s) { return s.current; }, kCurrent);
  // Each relearning that began (automatic or a retry), marked at the foot.
  bool labelled = false;
  for (const RelearnRecord& r : t.relearnings) {
    if (r.t_s < t0) continue;
    const int x = px(r.t_s);
    cv::drawMarker(img, {x, top + kPlotH - 6}, kCurrent, cv::MARKER_TRIANGLE_UP, 9, 2);
    if (!labelled) {
      plotText(img, r.retry ? "retry" : (r.global ? "relearn all" : "relearn"), x + 6,
               top + kPlotH - 4, 0.33);
      labelled = true;
    }
  }
  cv::rectangle(img, {kLeft, top}, {kLeft + kPlotW, top + kPlotH}, kMark, 1);
  const int lx = kLeft + kPlotW + 10;
  const auto legend = [&](int row, const cv::Scalar& c, const std::string& s) {
    const int y = top + 14 + 16 * row;
    cv::line(img, {lx, y - 4}, {lx + 18, y - 4}, c, 2);
    plotText(img, s, lx + 22, y, 0.36);
  };
  legend(0, kCurrent, "robot's map");
  legend(1, kFrozen, "map before change");
  legend(2, kTruth, "ground truth, new");
  legend(3, kTruth, "97 % of it (dashed)");
  legend(4, kMark, "change start/end");
  cv::drawMarker(img, {lx + 9, top + 14 + 16 * 5 - 4}, kCurrent, cv::MARKER_TRIANGLE_UP, 9, 2);
  plotText(img, "relearning began", lx + 22, top + 14 + 16 * 5, 0.36);
}

}  // namespace

vision::RgbImage drawAccuracyOverTime(const std::vector<const IlluminationTrial*>& trials) {
  const int n = std::max(1, static_cast<int>(trials.size()));
  const int w = kLeft + kPlotW + kRight;
  const int h = 30 + n * (kTop + kPlotH + kGap);
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  plotText(img, "Segmentation accuracy on the test views under the light in force", kLeft, 18, 0.5);
  int top = 30 + kTop;
  for (const IlluminationTrial* t : trials) {
    if (t != nullptr && t->ok) drawPanel(img, top, *t);
    top += kTop + kPlotH + kGap;
  }
  return toRgbImage(img);
}

}  // namespace autochroma::app
