// Colour-coded objects found among a frame's regions, and the landmark
// observations they give the particle filter.
//
// The checks come from the world model (see landmarks.hpp): a beacon is two
// regions of its two colours, vertically adjacent, horizontally overlapping, of
// similar widths and in its colour order; a goal is one region of its colour
// that straddles the lens height as the goal does and whose width fits the
// distance its height gives; a ball is one compact region below the horizon.
// Every object must clear a minimum area and fill, and stand where its heights
// put it relative to the horizon row.
//
// Distances come from known sizes: a vertical extent of known heights (the
// beacon from the top of its top band to the foot of its bottom band, the goal
// from its top to its foot) gives the distance through the difference of the
// two edges' elevations; the ball's angular diameter gives its range. An object
// touching the image border gives a bearing and no distance: part of it is cut.
// So does one whose top or foot another colour's region meets across its whole
// width and beyond: something in front hides that edge (a robot before a
// beacon's foot). A region as wide as the object meeting it, such as a beacon's
// white pole under its bands, is taken as part of it, not as an occluder.
//
// The projection is planning::PinholeCamera's, which expectedView() uses too:
// the column depends only on the bearing (x = W/2 - f_h tan(bearing - pan)),
// the row only on the elevation from the lens (y = H/2 - f_v tan(elevation -
// tilt)); pixel i spans [i, i + 1). The beacon, goal and ball tests each have
// a file of their own (beacon_detection.cpp, goal_detection.cpp,
// ball_detection.cpp); object_detector.cpp holds what they share.
//
// detect() allocates nothing: its scratch is sized by the constructor, and the
// caller's output keeps its capacity from frame to frame.
#pragma once

#include <array>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "localization/observation_model.hpp"
#include "perception/landmarks.hpp"
#include "planning/pinhole.hpp"
#include "planning/target_pose.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {

enum class DetectionKind : uint8_t { kBeacon, kGoal, kBall };

struct Detection {
  DetectionKind kind = DetectionKind::kBall;
  int landmark = -1;         // index into LandmarkTable::landmarks; -1 for a ball
  int spec = -1;             // index into the table's beacons, goals or balls
  planning::ImageBox box;    // pixels [x0, x1) x [y0, y1); both bands of a beacon
  double bearing_rad = 0.0;  // robot frame, left positive, head pan included
  double bearing_sigma_rad = 0.0;
  double distance_m = 0.0;  // horizontal, from the lens to the object's centre
  double distance_sigma_m = 0.0;
  bool has_distance = false;
  bool clipped = false;     // touches the image border
  bool occluded = false;    // an edge the distance needs is hidden by something in front
  double confidence = 0.0;  // (0, 1]: smaller, clipped or less regular is lower
};

struct DetectorParams {
  int min_band_area_px = 12;  // each beacon band
  int min_goal_area_px = 40;
  int min_ball_area_px = 8;
  double min_fill = 0.5;  // region pixels over its box's pixels
  // A seen size (or aspect ratio) may be off the one expected by this factor.
  double size_tolerance = 2.0;
  double ball_aspect_tolerance = 1.6;  // width over height, either way
  // Beacon bands: narrower over wider width, shared columns over the narrower
  // width, and the rows between them as a fraction of their mean height (plus
  // one row for rounding; a negative gap is an overlap, allowed as far).
  double min_band_width_ratio = 0.6;
  double min_band_overlap = 0.6;
  double max_band_gap = 0.5;
  // How far (pixels) an object may reach across the horizon row it should not
  // cross: head jitter moves the row.
  double horizon_tolerance_px = 8.0;
  double min_distance_m = 0.1;  // estimates outside these are implausible
  double max_distance_m = 12.0;
  double bearing_sigma_rad = 2.5 * std::numbers::pi / 180;
  // Distance sigma: this fraction of the distance, grown by the rounding of
  // the edges (distance_rounding_px over the extent the distance came from, in
  // pixels) for small, far objects, and never below the floor.
  double distance_sigma_fraction = 0.12;
  double distance_rounding_px = 0.5;
  double distance_sigma_floor_m = 0.02;
  bool goal_distances = false;  // see detectGoal(): biased short by the goal's depth
  double goal_bearing_sigma_rad = 5.0 * std::numbers::pi / 180;
  int max_candidates_per_color = 8;  // regions tried, largest first
  // A goal stands on the floor: once the floor's colours are known, at least
  // this share of the two rows under its foot must show them, unless
  // something in front hides the foot. A beacon's band cut by the image
  // border, over its pole, is not taken for a goal.
  double min_floor_under_goal = 0.5;
  // A goal whose top or foot is hidden shows at least 1 / this of the width
  // its other edge's distance gives it.
  double max_goal_hidden_width_factor = 4.0;
};

// Whether a detector can be built: intrinsics that can be a camera
// (planning::checkIntrinsics), params in range, and a table whose entries are
// labels and sizes. The error names what is wrong.
base::Status checkDetector(const LandmarkTable& table, const hal::CameraIntrinsics& camera,
                           const DetectorParams& params = {});

class ObjectDetector {
 public:
  // For a table, intrinsics or params from outside the code: the error of
  // checkDetector(), or the detector.
  static base::Expected<ObjectDetector> create(LandmarkTable table,
                                               const hal::CameraIntrinsics& camera,
                                               const DetectorParams& params = {});
  // Requires checkDetector() to pass (asserted): for a table built from a
  // checked world (buildLandmarkTable) and intrinsics a world file gave.
  ObjectDetector(LandmarkTable table, const hal::CameraIntrinsics& camera,
                 const DetectorParams& params = {});

  // Clears `out` and fills it with this frame's objects: at most one per beacon,
  // goal and ball of the table. `regions` must come from a label image of the
  // intrinsics' size; `camera` is the lens pose when the frame was taken.
  void detect(const vision::RegionExtractor& regions, const hal::CameraPose& camera,
              std::vector<Detection>& out);

  const LandmarkTable& table() const { return table_; }
  std::span<const localization::Landmark> landmarks() const { return table_.landmarks; }
  const planning::PinholeCamera& geometry() const { return geometry_; }
  const DetectorParams& params() const { return params_; }

 private:
  struct BandPair {
    const vision::Region* top = nullptr;
    const vision::Region* bottom = nullptr;
    int beacon = -1;
    double score = 0.0;
  };

  bool touchesBorder(const vision::Region& r) const;
  bool isUsed(const vision::Region* r) const;
  // Whether a region of another colour meets r's top (or foot) across all of
  // its columns and reaches more than a pixel past them on a side. Floor
  // colours at the foot of an object standing on the floor do not count, nor
  // does base_color (a beacon's pole) at the foot.
  bool edgeCovered(const vision::RegionExtractor& regions, const vision::Region& r, bool top_edge,
                   bool stands_on_floor, int base_color = -1) const;
  // The share of the `rows` rows under r's foot, across its columns, that
  // shows the floor's colours; -1 when no floor colour shows anywhere in the
  // frame (the carpet is not learnt yet, so nothing can be said).
  double floorShareUnder(const vision::RegionExtractor& regions, const vision::Region& r,
                         int rows) const;
  bool plausibleBand(const vision::Region& band, double width_m, double height_m) const;
  bool horizonAllows(const vision::Region& r, double z_bottom_m, double z_top_m,
                     const hal::CameraPose& camera) const;
  void findBandPairs(const vision::RegionExtractor& regions, const hal::CameraPose& camera);
  bool detectBeacon(const BandPair& pair, const vision::RegionExtractor& regions,
                    const hal::CameraPose& camera, Detection& out) const;
  bool detectGoal(const vision::Region& r, int goal, const vision::RegionExtractor& regions,
                  const hal::CameraPose& camera, Detection& out) const;
  bool detectBall(const vision::Region& r, int ball, const hal::CameraPose& camera,
                  Detection& out) const;
  // Bearing and its sigma from a visible column span [x0, x1), pan included.
  void setBearing(double x0_px, double x1_px, bool clipped, const hal::CameraPose& camera,
                  Detection& out) const;
  void setDistance(double distance_m, double extent_px, Detection& out) const;

  LandmarkTable table_;
  planning::PinholeCamera geometry_;
  DetectorParams params_;
  std::array<bool, 256> floor_color_{};      // by label: the table's floor_colors
  std::vector<BandPair> pairs_;              // scratch, reserved by the constructor
  std::vector<const vision::Region*> used_;  // regions already given to an object
};

// The landmark observations among `detections` (balls are skipped), appended to
// `out`; and the same as a new vector.
void appendObservations(std::span<const Detection> detections,
                        std::vector<localization::LandmarkObservation>& out);
std::vector<localization::LandmarkObservation> toObservations(
    std::span<const Detection> detections);

}  // namespace autochroma::perception
