// Localisation from the colour-coded landmarks a frame shows: the frame is
// segmented with the colour map learnt so far, the landmarks among its regions
// are detected (object_detector.hpp), and the particle filter, moved by the
// odometry, is corrected by them and resampled. Seed 000 localises this way
// with each colour it has learnt, and the paper's localisation test walks
// with the same: the learning robot (RobotContext) and the evaluation walk
// (app/localization_test.cpp) both run this one.
//
// One cycle is segment(), predict(), correct(), in any order of the first two;
// segment() alone serves a robot that does not localise (dead reckoning) but
// needs the frame's labels. Nothing allocates after the first frames.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "hal/pose.hpp"
#include "localization/observation_model.hpp"
#include "localization/particle_filter.hpp"
#include "perception/landmarks.hpp"
#include "perception/object_detector.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {

struct LocaliserParams {
  // Regions smaller than this are left out of a frame's regions, and so out
  // of the detector's sight: a landmark's band is at least this large.
  int min_region_px = 12;
  DetectorParams detector;
};

// Whether a localiser can be built: checkDetector() and
// localization::checkFilterParams(), the first error.
base::Status checkLocaliser(const LandmarkTable& table, const hal::CameraIntrinsics& camera,
                            const localization::ParticleFilterParams& filter,
                            const LocaliserParams& params = {});

class LandmarkLocaliser {
 public:
  // For a table, intrinsics or params from outside the code: the error of
  // checkLocaliser(), or the localiser.
  static base::Expected<LandmarkLocaliser> create(LandmarkTable table,
                                                  const hal::CameraIntrinsics& camera,
                                                  const localization::ParticleFilterParams& filter,
                                                  const LocaliserParams& params = {});
  // Requires checkLocaliser() to pass (asserted). The particles start uniform
  // over the filter's field; start() puts them about a known pose.
  LandmarkLocaliser(LandmarkTable table, const hal::CameraIntrinsics& camera,
                    const localization::ParticleFilterParams& filter,
                    const LocaliserParams& params = {});

  // The particles about `pose` with `sigma`; false (and nothing changed) for
  // a pose or sigma the filter refuses.
  bool start(const hal::Pose2D& pose, const localization::PoseSigma& sigma) {
    return filter_.initialize(pose, sigma);
  }

  // The frame's labels and regions under `map`.
  void segment(const hal::FrameView& frame, const vision::ColorMap& map);
  // Odometry moves the particles; non-finite odometry is ignored (false).
  bool predict(const hal::Odometry& odometry) { return filter_.predict(odometry); }
  // The landmarks among the last segmented frame's regions, seen with the
  // lens at `lens` and taken at `timestamp_us`, correct the particles, which
  // are then resampled.
  void correct(const hal::CameraPose& lens, int64_t timestamp_us);

  localization::PoseEstimate estimate() const { return filter_.estimate(); }

  // Of the last segmented frame: its labels and regions, and (once corrected)
  // the landmarks seen in it and what they told the filter.
  const vision::LabelImage& labels() const { return labels_; }
  const vision::RegionExtractor& regions() const { return regions_; }
  std::span<const Detection> detections() const { return detections_; }
  std::span<const localization::LandmarkObservation> observations() const { return observations_; }

  const localization::ParticleFilter& filter() const { return filter_; }
  const ObjectDetector& detector() const { return detector_; }
  const LandmarkTable& table() const { return detector_.table(); }
  std::span<const localization::Landmark> landmarks() const { return detector_.landmarks(); }

 private:
  LocaliserParams params_;
  ObjectDetector detector_;
  localization::ParticleFilter filter_;
  vision::LabelImage labels_;
  vision::RegionExtractor regions_;
  std::vector<Detection> detections_;
  std::vector<localization::LandmarkObservation> observations_;
};

}  // namespace autochroma::perception
