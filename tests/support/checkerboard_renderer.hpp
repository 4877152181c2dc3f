// Photographs of a flat chessboard through a known lens, for the calibration
// tests: a pinhole (fx, fy, cx, cy) with Brown-Conrady radial distortion
// (k1, k2, as hal/lens_distortion.hpp models it and OpenCV fits it), each
// pixel supersampled so the edges are antialiased as a real sensor's are.
//
// A pixel's ray comes from undistorting its position (hal::undistortRadius),
// and meets the board's plane; the board has columns x rows inner corners,
// the first at the board's origin, the squares around them one square beyond
// the outer corners, then a white margin one square wide, on grey.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hal/lens_distortion.hpp"

namespace autochroma::test_support {

struct TrueLens {
  int width_px = 640;
  int height_px = 480;
  double fx = 600, fy = 600, cx = 320, cy = 240;
  double k1 = 0, k2 = 0;
};

struct Board {
  int columns = 9;  // inner corners
  int rows = 6;
  double square_mm = 25;
};

// Where the board is: turned by rx, then ry, then rz (radians, about the
// camera's x right, y down, z forward axes), its centre at `centre_mm` in the
// camera's frame.
struct BoardPose {
  double rx = 0, ry = 0, rz = 0;
  std::array<double, 3> centre_mm{0, 0, 500};
};

using Matrix3 = std::array<std::array<double, 3>, 3>;

inline Matrix3 rotation(double rx, double ry, double rz) {
  const double cx = std::cos(rx), sx = std::sin(rx);
  const double cy = std::cos(ry), sy = std::sin(ry);
  const double cz = std::cos(rz), sz = std::sin(rz);
  const Matrix3 x{{{1, 0, 0}, {0, cx, -sx}, {0, sx, cx}}};
  const Matrix3 y{{{cy, 0, sy}, {0, 1, 0}, {-sy, 0, cy}}};
  const Matrix3 z{{{cz, -sz, 0}, {sz, cz, 0}, {0, 0, 1}}};
  auto mul = [](const Matrix3& a, const Matrix3& b) {
    Matrix3 m{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          m[i][j] += a[i][k] * b[k][j];
    return m;
  };
  return mul(z, mul(y, x));
}

// Grey levels, row-major, width x height.
inline std::vector<uint8_t> renderBoard(const TrueLens& lens, const Board& board,
                                        const BoardPose& pose, int supersample = 3) {
  hal::CameraIntrinsics radial;
  radial.distortion_k1 = lens.k1;
  radial.distortion_k2 = lens.k2;
  // undistortRadius is a Newton iteration; a table over the distorted radius
  // (linear between 16384 samples: off by ~1e-9) makes the 40 million rays
  // of a test's views quick.
  const double max_rd = 1.01 * std::hypot(std::max(lens.cx, lens.width_px - lens.cx) / lens.fx,
                                          std::max(lens.cy, lens.height_px - lens.cy) / lens.fy);
  constexpr int kTable = 16384;
  std::vector<double> undistorted(kTable + 2);
  for (int i = 0; i <= kTable + 1; ++i)
    undistorted[i] = hal::undistortRadius(radial, max_rd * i / kTable);
  auto undistort = [&](double rd) {
    const double at = std::min(rd / max_rd * kTable, static_cast<double>(kTable));
    const int i = static_cast<int>(at);
    return undistorted[i] + (at - i) * (undistorted[i + 1] - undistorted[i]);
  };
  const Matrix3 r = rotation(pose.rx, pose.ry, pose.rz);
  const double s = board.square_mm;
  // The board's centre, in its own frame, goes to centre_mm.
  const double bx = (board.columns - 1) * s / 2, by = (board.rows - 1) * s / 2;
  std::array<double, 3> t{};
  for (int i = 0; i < 3; ++i)
    t[i] = pose.centre_mm[i] - (r[i][0] * bx + r[i][1] * by);
  const std::array<double, 3> normal{r[0][2], r[1][2], r[2][2]};
  const double plane = normal[0] * t[0] + normal[1] * t[1] + normal[2] * t[2];

  auto shade = [&](double u, double v) -> double {
    const double xd = (u - lens.cx) / lens.fx, yd = (v - lens.cy) / lens.fy;
    const double rd = std::hypot(xd, yd);
    const double scale = rd > 0 ? undistort(rd) / rd : 1.0;
    const std::array<double, 3> ray{xd * scale, yd * scale, 1.0};
    const double along = normal[0] * ray[0] + normal[1] * ray[1] + normal[2] * ray[2];
    if (std::abs(along) < 1e-12) return 110;
    const double lambda = plane / along;
    if (lambda <= 0) return 110;
    std::array<double, 3> d{};
    for (int i = 0; i < 3; ++i)
      d[i] = lambda * ray[i] - t[i];
    // Into the board's frame (R transposed).
    const double x = r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2];
    const double y = r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2];
    const double i = std::floor(x / s), j = std::floor(y / s);
    if (i >= -1 && i <= board.columns - 1 && j >= -1 && j <= board.rows - 1)
      return (static_cast<long long>(i + j) % 2 == 0) ? 235 : 25;
    if (i >= -2 && i <= board.columns && j >= -2 && j <= board.rows) return 235;  // margin
    return 110;
  };

  std::vector<uint8_t> grey(static_cast<size_t>(lens.width_px) * lens.height_px);
  const double step = 1.0 / supersample;
  for (int v = 0; v < lens.height_px; ++v) {
    for (int u = 0; u < lens.width_px; ++u) {
      double sum = 0;
      // Pixel (u, v) covers [u - 0.5, u + 0.5): OpenCV's pixel centres.
      for (int a = 0; a < supersample; ++a)
        for (int b = 0; b < supersample; ++b)
          sum += shade(u - 0.5 + (b + 0.5) * step, v - 0.5 + (a + 0.5) * step);
      grey[static_cast<size_t>(v) * lens.width_px + u] =
          static_cast<uint8_t>(std::lround(sum / (supersample * supersample)));
    }
  }
  return grey;
}

// Fifteen poses over the whole view, tilted up to 40 degrees every way, from
// 420 to 650 mm: what a careful person photographs.
inline std::vector<BoardPose> calibrationPoses() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  return {
      {0 * kDeg, 0 * kDeg, 0 * kDeg, {0, 0, 520}},
      {25 * kDeg, 0 * kDeg, 5 * kDeg, {-110, -75, 560}},
      {-25 * kDeg, 0 * kDeg, -5 * kDeg, {110, -75, 560}},
      {0 * kDeg, 30 * kDeg, 3 * kDeg, {-110, 75, 560}},
      {0 * kDeg, -30 * kDeg, -3 * kDeg, {110, 75, 560}},
      {20 * kDeg, 20 * kDeg, 10 * kDeg, {0, -90, 600}},
      {-20 * kDeg, -20 * kDeg, -10 * kDeg, {0, 90, 600}},
      {35 * kDeg, -10 * kDeg, 0 * kDeg, {-60, 0, 480}},
      {-35 * kDeg, 10 * kDeg, 0 * kDeg, {60, 0, 480}},
      {10 * kDeg, 40 * kDeg, 0 * kDeg, {-40, 30, 620}},
      {-10 * kDeg, -40 * kDeg, 0 * kDeg, {40, -30, 620}},
      {5 * kDeg, 5 * kDeg, 30 * kDeg, {-130, 0, 650}},
      {-5 * kDeg, -5 * kDeg, -30 * kDeg, {130, 0, 650}},
      {15 * kDeg, -15 * kDeg, 90 * kDeg, {0, 0, 560}},
      {0 * kDeg, 0 * kDeg, 0 * kDeg, {-90, -60, 420}},
  };
}

}  // namespace autochroma::test_support
