// Labels the bird-eye pixels from the laser (seed 001, figure 3): free where
// the occupancy grid says the floor is free, obstacle where it says occupied
// and everywhere behind such a cell as seen from the mirror (the walls are
// taller than the viewpoint, so what the camera sees there is the wall), and
// unknown elsewhere. Unknown pixels and the robot's own body are neither
// trained on nor scored.
//
// What a pixel is labelled with is what it shows. Far from the robot one omni
// pixel fills many bird-eye pixels, so a bird-eye pixel shows the floor point
// its (nearest) omni pixel's centre looks at, not the floor under its own
// centre: that point is the one labelled.
//
// Each label is decided on that point's own line of sight from the mirror's
// axis: it is an obstacle if the line meets an occupied cell first, free if
// its cell is free and the laser has seen the floor along the whole line
// (the unknown cells between beams, beside free ones, and stretches no
// longer than `max_unknown_gap_m` aside), and unknown otherwise. The floor behind something the
// laser never saw the face of (a wall seen edge-on, the inside of a wall) is
// not claimed free just because another pose saw it.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "freespace/bird_eye.hpp"
#include "freespace/laser_labeler_params.hpp"
#include "freespace/occupancy_grid.hpp"
#include "hal/pose.hpp"

namespace autochroma::freespace {

inline constexpr uint8_t kObstacle = 0;
inline constexpr uint8_t kFree = 1;
inline constexpr uint8_t kUnknown = 255;

class LaserLabeler {
 public:
  explicit LaserLabeler(const BirdEyeView& view, const LaserLabelerParams& params = {});

  // The label mask (CV_8UC1: kFree, kObstacle, kUnknown) of the view taken
  // with the mirror axis at `camera` (world frame; theta is the robot's heading).
  void label(const OccupancyGrid& grid, const hal::Pose2D& camera, cv::Mat& labels) const;

  // The floor point (robot frame, metres) bird-eye pixel (col, row) shows;
  // false for a pixel outside the valid mask or looking above the horizon.
  bool sampleOf(int col, int row, double& x_m, double& y_m) const;

 private:
  struct Sample {
    int pixel;  // row * size + col
    float x_m, y_m, range_m;
    int ray;
  };
  LaserLabelerParams params_;
  int size_ = 0;
  int rays_ = 0;
  double min_range_m_ = 0.0;  // where lines of sight start: the edge of the robot's body
  double max_range_m_ = 0.0;
  std::vector<Sample> samples_;
  std::vector<int> sample_of_pixel_;      // -1: none
  std::vector<float> ray_cos_, ray_sin_;  // robot frame
};

// One view, labelled by a labeler built for it (a labeler is worth keeping
// for many views of one camera).
void labelBirdEye(const BirdEyeView& view, const OccupancyGrid& grid, const hal::Pose2D& camera,
                  cv::Mat& labels);

}  // namespace autochroma::freespace
