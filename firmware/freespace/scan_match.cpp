#include "freespace/scan_match.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autochroma::freespace {
namespace {

// Solves the 3x3 system a x = b by Gaussian elimination with partial
// pivoting; false when it is singular.
bool solve3(std::array<double, 9> a, std::array<double, 3> b, std::array<double, 3>& x) {
  for (int c = 0; c < 3; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 3; ++r)
      if (std::abs(a[r * 3 + c]) > std::abs(a[pivot * 3 + c])) pivot = r;
    if (std::abs(a[pivot * 3 + c]) < 1e-12) return false;
    if (pivot != c) {
      for (int k = 0; k < 3; ++k)
        std::swap(a[c * 3 + k], a[pivot * 3 + k]);
      std::swap(b[c], b[pivot]);
    }
    for (int r = c + 1; r < 3; ++r) {
      const double f = a[r * 3 + c] / a[c * 3 + c];
      for (int k = c; k < 3; ++k)
        a[r * 3 + k] -= f * a[c * 3 + k];
      b[r] -= f * b[c];
    }
  }
  for (int r = 2; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < 3; ++k)
      s -= a[r * 3 + k] * x[k];
    x[r] = s / a[r * 3 + r];
  }
  return true;
}

// Sum of (1 - F)^2 over the points at `pose`, with the Gauss-Newton system
// when `h` and `g` are given.
double polishCost(const LikelihoodField& field, std::span<const ScanPoint> points,
                  const hal::Pose2D& pose, std::array<double, 9>* h, std::array<double, 3>* g) {
  const double c = std::cos(pose.theta_rad);
  const double s = std::sin(pose.theta_rad);
  double cost = 0.0;
  if (h != nullptr) h->fill(0.0);
  if (g != nullptr) g->fill(0.0);
  for (const ScanPoint& p : points) {
    const double px = p.x_m, py = p.y_m;
    double gx = 0, gy = 0;
    const double f =
        field.interpolate(pose.x_m + c * px - s * py, pose.y_m + s * px + c * py, gx, gy);
    const double r = 1.0 - f;
    cost += r * r;
    if (h == nullptr) continue;
    // d(residual)/d(x, y, theta) = -grad F . d(world point)/d(pose)
    const std::array<double, 3> j{-gx, -gy, -(gx * (-s * px - c * py) + gy * (c * px - s * py))};
    for (int a = 0; a < 3; ++a) {
      (*g)[a] += j[a] * r;
      for (int b = 0; b < 3; ++b)
        (*h)[a * 3 + b] += j[a] * j[b];
    }
  }
  return cost;
}

// The directions a match may move the pose in: the translation's principal
// directions and theta, each either free or held at the start.
struct Directions {
  double ex = 1.0, ey = 0.0;  // the major axis; the minor is (-ey, ex)
  bool major = true, minor = true, theta = true;
};

// Levenberg-Marquardt from `start`, moving only along the free directions
// (a direction the points do not constrain has nothing to solve for).
hal::Pose2D polish(const LikelihoodField& field, std::span<const ScanPoint> points,
                   const hal::Pose2D& start, const Directions& free, int iterations) {
  // Columns: the major axis, the minor axis, theta.
  const std::array<double, 9> basis{free.ex, -free.ey, 0, free.ey, free.ex, 0, 0, 0, 1};
  const std::array<bool, 3> moves{free.major, free.minor, free.theta};
  hal::Pose2D pose = start;
  std::array<double, 9> h{};
  std::array<double, 3> g{};
  double cost = polishCost(field, points, pose, &h, &g);
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    // The system in the basis: B^T H B z = -B^T g, held directions fixed.
    std::array<double, 9> hb{};
    std::array<double, 3> gb{};
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < 3; ++k)
        gb[a] += basis[k * 3 + a] * g[k];
      for (int b = 0; b < 3; ++b)
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            hb[a * 3 + b] += basis[k * 3 + a] * h[k * 3 + l] * basis[l * 3 + b];
    }
    const double floor = 1e-9 * (hb[0] + hb[4] + hb[8]) + 1e-12;
    for (int a = 0; a < 3; ++a) {
      if (moves[a]) {
        hb[a * 4] += lambda * hb[a * 4] + floor;
        continue;
      }
      for (int b = 0; b < 3; ++b)
        hb[a * 3 + b] = hb[b * 3 + a] = 0.0;
      hb[a * 4] = 1.0;
      gb[a] = 0.0;
    }
    std::array<double, 3> z{};
    if (!solve3(hb, {-gb[0], -gb[1], -gb[2]}, z)) break;
    std::array<double, 3> step{};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        step[k] += basis[k * 3 + a] * z[a];
    const hal::Pose2D next{pose.x_m + step[0], pose.y_m + step[1], pose.theta_rad + step[2]};
    std::array<double, 9> h_next{};
    std::array<double, 3> g_next{};
    const double next_cost = polishCost(field, points, next, &h_next, &g_next);
    if (next_cost < cost) {
      pose = next;
      cost = next_cost;
      h = h_next;
      g = g_next;
      lambda = std::max(1e-6, lambda * 0.3);
      if (std::abs(step[0]) + std::abs(step[1]) < 1e-5 && std::abs(step[2]) < 1e-6) break;
    } else {
      lambda *= 10.0;
    }
  }
  return pose;
}

double meanField(const LikelihoodField& field, std::span<const ScanPoint> points,
                 const hal::Pose2D& pose) {
  if (points.empty()) return 0.0;
  const double c = std::cos(pose.theta_rad);
  const double s = std::sin(pose.theta_rad);
  double sum = 0.0;
  for (const ScanPoint& p : points) {
    double gx = 0, gy = 0;
    sum += field.interpolate(pose.x_m + c * p.x_m - s * p.y_m, pose.y_m + s * p.x_m + c * p.y_m, gx,
                             gy);
  }
  return sum / static_cast<double>(points.size());
}

ScanMatch refuse(const hal::Pose2D& predicted, std::string reason, int points) {
  ScanMatch m;
  m.status = MatchStatus::kRefused;
  m.reason = std::move(reason);
  m.pose = predicted;
  m.best = predicted;
  m.points = points;
  return m;
}

struct Candidate {
  float bound;
  int theta;  // lattice indices, from -n to n
  int x;
  int y;
};

}  // namespace

std::vector<ScanPoint> scanPoints(const hal::RangeScan& scan, double min_range_m) {
  std::vector<ScanPoint> out;
  if (!std::isfinite(scan.start_angle_rad) || !std::isfinite(scan.increment_rad) ||
      !(scan.max_range_m > 0))
    return out;
  out.reserve(scan.ranges_m.size());
  for (size_t b = 0; b < scan.ranges_m.size(); ++b) {
    const double r = scan.ranges_m[b];
    if (!std::isfinite(r) || r < min_range_m || r >= scan.max_range_m * 0.999) continue;
    const double a = scan.start_angle_rad + static_cast<double>(b) * scan.increment_rad;
    out.push_back({static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a))});
  }
  return out;
}

ScanMatch matchScan(const LikelihoodField& field, std::span<const ScanPoint> all_points,
                    const hal::Pose2D& predicted, const ScanMatchParams& params) {
  // Thin the scan evenly to at most max_points, and drop what is not finite.
  std::vector<ScanPoint> points;
  const size_t keep = std::max<size_t>(1, params.max_points);
  const double stride =
      all_points.size() > keep ? static_cast<double>(all_points.size()) / keep : 1.0;
  for (double i = 0; i < static_cast<double>(all_points.size()); i += stride) {
    const ScanPoint& p = all_points[static_cast<size_t>(i)];
    if (std::isfinite(p.x_m) && std::isfinite(p.y_m)) points.push_back(p);
  }
  const int n = static_cast<int>(points.size());
  if (!std::isfinite(predicted.x_m) || !std::isfinite(predicted.y_m) ||
      !std::isfinite(predicted.theta_rad))
    return refuse(predicted, "the predicted pose is not finite", n);
  if (n < params.min_points)
    return refuse(predicted,
                  "the scan has " + std::to_string(n) + " usable points, under " +
                      std::to_string(params.min_points),
                  n);
  if (field.empty() || field.points() < static_cast<size_t>(params.min_points))
    return refuse(predicted,
                  "the map has " + std::to_string(field.points()) + " points, under " +
                      std::to_string(params.min_points),
                  n);
  const double cell = field.params().cell_m;
  if (!(params.search_xy_m >= 0) || !(params.search_theta_rad >= 0) || !(params.theta_step_rad > 0))
    return refuse(predicted, "the search window is not valid", n);
  const int nx = static_cast<int>(std::ceil(params.search_xy_m / cell - 1e-9));
  const int nt =
      static_cast<int>(std::ceil(params.search_theta_rad / params.theta_step_rad - 1e-9));
  const int side = 2 * nx + 1;
  const int thetas = 2 * nt + 1;

  // The points' cells at the predicted translation, for every theta: a
  // lattice pose then only shifts them by whole cells.
  std::vector<int> cells(static_cast<size_t>(thetas) * static_cast<size_t>(n) * 2);
  for (int k = 0; k < thetas; ++k) {
    const double theta = predicted.theta_rad + (k - nt) * params.theta_step_rad;
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    int* out = cells.data() + static_cast<size_t>(k) * static_cast<size_t>(n) * 2;
    for (int i = 0; i < n; ++i) {
      const ScanPoint& p = points[static_cast<size_t>(i)];
      out[2 * i] = field.cellX(predicted.x_m + c * p.x_m - s * p.y_m);
      out[2 * i + 1] = field.cellY(predicted.y_m + s * p.x_m + c * p.y_m);
    }
  }
  const auto scoreAt = [&](int k, int dx, int dy, bool coarse) {
    const int* c = cells.data() + static_cast<size_t>(k) * static_cast<size_t>(n) * 2;
    float sum = 0.0F;
    for (int i = 0; i < n; ++i)
      sum += coarse ? field.coarse(c[2 * i] + dx, c[2 * i + 1] + dy)
                    : field.fine(c[2 * i] + dx, c[2 * i + 1] + dy);
    return sum;
  };

  // Coarse candidates: blocks of (2r + 1)^2 fine cells, each bounded by the
  // dilated field at its centre.
  const int r = std::max(0, field.params().coarse_radius_cells);
  const int block = 2 * r + 1;
  std::vector<Candidate> candidates;
  for (int k = 0; k < thetas; ++k)
    for (int by = -nx + r; by - r <= nx; by += block)
      for (int bx = -nx + r; bx - r <= nx; bx += block)
        candidates.push_back({scoreAt(k, bx, by, true), k, bx, by});
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });

  // Branch and bound, keeping every pose within ambiguity_nats of the best.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<float> scores(static_cast<size_t>(thetas) * side * side, nan);
  const auto at = [&](int k, int dx, int dy) -> float& {
    return scores[(static_cast<size_t>(k) * side + static_cast<size_t>(dy + nx)) * side +
                  static_cast<size_t>(dx + nx)];
  };
  float best = -1.0F;
  int best_k = nt, best_x = 0, best_y = 0;
  int scored = 0;
  const auto slack = static_cast<float>(params.ambiguity_nats);
  for (const Candidate& cand : candidates) {
    if (cand.bound < best - slack) break;
    for (int dy = std::max(-nx, cand.y - r); dy <= std::min(nx, cand.y + r); ++dy) {
      for (int dx = std::max(-nx, cand.x - r); dx <= std::min(nx, cand.x + r); ++dx) {
        const float s = scoreAt(cand.theta, dx, dy, false);
        at(cand.theta, dx, dy) = s;
        ++scored;
        if (s > best) {
          best = s;
          best_k = cand.theta;
          best_x = dx;
          best_y = dy;
        }
      }
    }
  }

  // The spread of the poses that fit nearly as well as the best: weights
  // exp(score - best), plus the lattice's own quantisation.
  double w_sum = 0, mx = 0, my = 0, mt = 0;
  for (int k = 0; k < thetas; ++k)
    for (int dy = -nx; dy <= nx; ++dy)
      for (int dx = -nx; dx <= nx; ++dx) {
        const float s = at(k, dx, dy);
        if (!(s >= best - slack)) continue;
        const double w = std::exp(static_cast<double>(s - best));
        w_sum += w;
        mx += w * dx * cell;
        my += w * dy * cell;
        mt += w * (k - nt) * params.theta_step_rad;
      }
  mx /= w_sum;
  my /= w_sum;
  mt /= w_sum;
  std::array<double, 9> cov{};
  for (int k = 0; k < thetas; ++k)
    for (int dy = -nx; dy <= nx; ++dy)
      for (int dx = -nx; dx <= nx; ++dx) {
        const float s = at(k, dx, dy);
        if (!(s >= best - slack)) continue;
        const double w = std::exp(static_cast<double>(s - best)) / w_sum;
        const std::array<double, 3> d{dx * cell - mx, dy * cell - my,
                                      (k - nt) * params.theta_step_rad - mt};
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            cov[a * 3 + b] += w * d[a] * d[b];
      }
  cov[0] += cell * cell / 12;
  cov[4] += cell * cell / 12;
  cov[8] += params.theta_step_rad * params.theta_step_rad / 12;

  ScanMatch m;
  m.points = n;
  m.poses_scored = scored;
  m.covariance = cov;

  // The translation's spread along its principal directions, and which
  // directions the scan constrains.
  const double a = cov[0], b = cov[1], c = cov[4];
  const double mean = (a + c) / 2;
  const double root = std::sqrt(std::max(0.0, (a - c) * (a - c) / 4 + b * b));
  const double major = mean + root, minor = std::max(0.0, mean - root);
  Directions free;
  if (std::abs(b) > 1e-15) {
    free.ex = b;
    free.ey = major - a;
  } else if (c > a) {
    free.ex = 0.0;
    free.ey = 1.0;
  }
  const double len = std::hypot(free.ex, free.ey);
  free.ex /= len;
  free.ey /= len;
  m.sigma_major_m = std::sqrt(major);
  m.sigma_minor_m = std::sqrt(minor);
  m.sigma_theta_rad = std::sqrt(cov[8]);
  free.major = m.sigma_major_m <= params.unconstrained_sigma_m;
  free.minor = m.sigma_minor_m <= params.unconstrained_sigma_m;
  free.theta = m.sigma_theta_rad <= params.unconstrained_sigma_rad;

  // Along the unconstrained directions the prediction stays; along the
  // others, the best lattice pose, polished finer than the lattice (kept if
  // it stays within two lattice steps and fits no worse).
  const double dx = best_x * cell;
  const double dy = best_y * cell;
  const double along_major = free.major ? dx * free.ex + dy * free.ey : 0.0;
  const double along_minor = free.minor ? -dx * free.ey + dy * free.ex : 0.0;
  const hal::Pose2D lattice{
      predicted.x_m + along_major * free.ex - along_minor * free.ey,
      predicted.y_m + along_major * free.ey + along_minor * free.ex,
      predicted.theta_rad + (free.theta ? (best_k - nt) * params.theta_step_rad : 0.0)};
  m.best = {predicted.x_m + dx, predicted.y_m + dy,
            hal::wrapAngle(predicted.theta_rad + (best_k - nt) * params.theta_step_rad)};
  m.pose = lattice;
  if (params.polish_iterations > 0 && (free.major || free.minor || free.theta)) {
    const hal::Pose2D fine = polish(field, points, lattice, free, params.polish_iterations);
    const bool near = std::abs(fine.x_m - lattice.x_m) <= 2 * cell &&
                      std::abs(fine.y_m - lattice.y_m) <= 2 * cell &&
                      std::abs(fine.theta_rad - lattice.theta_rad) <= 2 * params.theta_step_rad;
    if (near && polishCost(field, points, fine, nullptr, nullptr) <=
                    polishCost(field, points, lattice, nullptr, nullptr))
      m.pose = fine;
  }
  m.pose.theta_rad = hal::wrapAngle(m.pose.theta_rad);
  const bool major_ok = free.major, minor_ok = free.minor, theta_ok = free.theta;

  const double best_quality = meanField(field, points, m.best);
  if (best_quality < params.min_quality) {
    ScanMatch refused = refuse(predicted,
                               "poor fit: mean field " + std::to_string(best_quality) + " under " +
                                   std::to_string(params.min_quality),
                               n);
    refused.quality = best_quality;
    refused.covariance = cov;
    return refused;
  }
  if (!major_ok && !minor_ok && !theta_ok)
    return refuse(predicted, "ambiguous: no direction is constrained", n);
  m.quality = meanField(field, points, m.pose);
  if (major_ok && minor_ok && theta_ok) {
    m.status = MatchStatus::kMatched;
  } else {
    m.status = MatchStatus::kPartial;
    m.reason = std::string("unconstrained:") +
               (major_ok ? "" : " translation along the major axis") +
               (minor_ok ? "" : " translation along the minor axis") + (theta_ok ? "" : " theta");
  }
  return m;
}

}  // namespace autochroma::freespace
