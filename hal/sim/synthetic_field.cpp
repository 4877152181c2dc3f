#include "sim/synthetic_field.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/random.hpp"
#include "hal/ycbcr.hpp"

namespace autochroma::sim {
namespace {

struct Rgb {
  double r, g, b;
};

// Albedos of the nine colours (RGB, 0..255), same order as kFieldColorNames.
constexpr std::array<Rgb, 9> kAlbedo{{{235, 95, 170},
                                      {235, 205, 40},
                                      {45, 110, 220},
                                      {250, 125, 25},
                                      {190, 25, 40},
                                      {25, 35, 105},
                                      {230, 230, 225},
                                      {45, 135, 60},
                                      {28, 28, 30}}};
constexpr Rgb kWall{175, 160, 130};

enum Color : uint8_t { kPink, kYellow, kBlue, kOrange, kRed, kDarkBlue, kWhite, kGreen, kBlack };

class Canvas {
 public:
  Canvas(int w, int h) : w_(w), h_(h), label_(static_cast<size_t>(w) * h, kBackground) {}

  void rect(double x0, double y0, double x1, double y1, uint8_t color) {
    for (int y = clampY(y0); y < clampY(y1); ++y) {
      for (int x = clampX(x0); x < clampX(x1); ++x)
        set(x, y, color);
    }
  }
  void disc(double cx, double cy, double radius, uint8_t color) {
    for (int y = clampY(cy - radius); y < clampY(cy + radius + 1); ++y) {
      for (int x = clampX(cx - radius); x < clampX(cx + radius + 1); ++x) {
        if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius) set(x, y, color);
      }
    }
  }
  // A line of `thickness` pixels from (x0, y0) to (x1, y1).
  void line(double x0, double y0, double x1, double y1, double thickness, uint8_t color) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    for (int y = 0; y < h_; ++y) {
      for (int x = 0; x < w_; ++x) {
        const double t =
            std::clamp(((x - x0) * (x1 - x0) + (y - y0) * (y1 - y0)) / (len * len), 0.0, 1.0);
        const double d = std::hypot(x - (x0 + t * (x1 - x0)), y - (y0 + t * (y1 - y0)));
        if (d <= thickness / 2) set(x, y, color);
      }
    }
  }
  uint8_t at(int x, int y) const { return label_[static_cast<size_t>(y) * w_ + x]; }
  std::vector<uint8_t> take() { return std::move(label_); }

 private:
  int clampX(double x) const { return std::clamp(static_cast<int>(std::lround(x)), 0, w_); }
  int clampY(double y) const { return std::clamp(static_cast<int>(std::lround(y)), 0, h_); }
  void set(int x, int y, uint8_t c) { label_[static_cast<size_t>(y) * w_ + x] = c; }

  int w_, h_;
  std::vector<uint8_t> label_;
};

uint8_t toByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

SyntheticField renderSyntheticField(const SyntheticFieldOptions& options) {
  const int w = options.width_px;
  const int h = options.height_px;
  const double sx = w / 208.0;  // the layout is drawn for 208 x 160 and scaled
  const double sy = h / 160.0;
  const double horizon = 52 * sy;

  Canvas c(w, h);
  c.rect(0, horizon, w, h, kGreen);
  // Field lines: a side line, the penalty box and part of the centre circle.
  c.line(0, 120 * sy, w, 96 * sy, 4 * sy, kWhite);
  c.line(150 * sx, 96 * sy, 200 * sx, h, 3 * sy, kWhite);
  c.line(20 * sx, 70 * sy, 60 * sx, 66 * sy, 2 * sy, kWhite);
  c.line(60 * sx, 66 * sy, 66 * sx, 84 * sy, 2 * sy, kWhite);
  for (int i = 0; i < 6; ++i) {
    const double a0 = 0.5 + 0.35 * i;
    const double a1 = a0 + 0.25;
    c.line((104 + 40 * std::cos(a0)) * sx, (150 - 22 * std::sin(a0)) * sy,
           (104 + 40 * std::cos(a1)) * sx, (150 - 22 * std::sin(a1)) * sy, 2 * sy, kWhite);
  }
  c.rect(10 * sx, 18 * sy, 70 * sx, horizon + 6 * sy, kYellow);      // yellow goal
  c.rect(18 * sx, 26 * sy, 62 * sx, horizon + 6 * sy, kBackground);  // its mouth
  c.rect(196 * sx, 34 * sy, 208 * sx, horizon + 2 * sy, kBlue);      // blue goal, far right
  c.rect(120 * sx, 4 * sy, 134 * sx, 22 * sy, kPink);                // beacon pink over blue
  c.rect(120 * sx, 22 * sy, 134 * sx, 40 * sy, kBlue);
  c.rect(120 * sx, 40 * sy, 134 * sx, horizon + 4 * sy, kWhite);
  c.rect(88 * sx, 20 * sy, 95 * sx, 30 * sy, kYellow);  // a far beacon, yellow over pink
  c.rect(88 * sx, 30 * sy, 95 * sx, 40 * sy, kPink);
  c.rect(88 * sx, 40 * sy, 95 * sx, horizon + 2 * sy, kWhite);
  c.disc(100 * sx, 128 * sy, 11 * sx, kOrange);  // ball
  // Robots: body, head, legs, each with a black shadow.
  struct Robot {
    double x, y, s;
    uint8_t color;
  };
  for (const Robot& r : {Robot{150, 60, 1.0, kRed}, Robot{76, 56, 0.6, kDarkBlue},
                         Robot{20, 88, 0.8, kRed}, Robot{172, 40, 0.45, kDarkBlue}}) {
    const auto at = [&](double dx, double dy) {
      return std::pair{(r.x + dx * r.s) * sx, (r.y + dy * r.s) * sy};
    };
    const auto [bx0, by0] = at(0, 0);
    const auto [bx1, by1] = at(40, 22);
    c.rect(bx0, by0, bx1, by1, r.color);
    const auto [hx, hy] = at(6, -8);
    c.disc(hx, hy, 5 * r.s * sx, r.color);
    for (double leg : {2.0, 12.0, 26.0, 34.0}) {
      const auto [lx0, ly0] = at(leg, 24);
      const auto [lx1, ly1] = at(leg + 4, 32);
      c.rect(lx0, ly0, lx1, ly1, r.color);
    }
    const auto [sx0, sy0] = at(2, 32);
    const auto [sx1, sy1] = at(40, 36);
    c.rect(sx0, sy0, sx1, sy1, kBlack);
  }
  for (int i = 0; i < 5; ++i)
    c.disc((30 + 12 * i) * sx, (140 - 3 * i) * sy, 2 * sx, kPink);
  c.rect(186 * sx, 130 * sy, 200 * sx, 140 * sy, kYellow);  // a sticker on the carpet

  SyntheticField out;
  out.frame = hal::Frame(w, h);
  base::Random rng(options.seed);
  for (int y = 0; y < h; ++y) {
    // Carpet brighter near the camera: a gradient a single Gaussian cannot fit.
    const double lighting =
        1.0 - options.lighting_gradient * (1.0 - (y - horizon) / std::max(1.0, h - horizon));
    for (int x = 0; x < w; ++x) {
      const uint8_t label = c.at(x, y);
      Rgb rgb = (label == kBackground) ? kWall : kAlbedo[label];
      const double gain = (label == kGreen) ? lighting : 1.0;
      const double r = rgb.r * gain + rng.normal(0.0, options.noise_sigma);
      const double g = rgb.g * gain + rng.normal(0.0, options.noise_sigma);
      const double b = rgb.b * gain + rng.normal(0.0, options.noise_sigma);
      const auto ycbcr = hal::rgbToYcbcrExact(r, g, b);
      uint8_t* px = out.frame.pixel(x, y);
      for (size_t i = 0; i < 3; ++i)
        px[i] = toByte(ycbcr[i]);
    }
  }
  out.truth = c.take();
  return out;
}

}  // namespace autochroma::sim
