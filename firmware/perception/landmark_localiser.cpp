#include "perception/landmark_localiser.hpp"

#include <cassert>
#include <utility>

#include "vision/segmentation.hpp"

namespace autochroma::perception {

base::Status checkLocaliser(const LandmarkTable& table, const hal::CameraIntrinsics& camera,
                            const localization::ParticleFilterParams& filter,
                            const LocaliserParams& params) {
  if (base::Status detector = checkDetector(table, camera, params.detector); !detector)
    return detector;
  return localization::checkFilterParams(filter);
}

base::Expected<LandmarkLocaliser> LandmarkLocaliser::create(
    LandmarkTable table, const hal::CameraIntrinsics& camera,
    const localization::ParticleFilterParams& filter, const LocaliserParams& params) {
  if (base::Status ok = checkLocaliser(table, camera, filter, params); !ok)
    return base::Error{ok.error()};
  return LandmarkLocaliser(std::move(table), camera, filter, params);
}

LandmarkLocaliser::LandmarkLocaliser(LandmarkTable table, const hal::CameraIntrinsics& camera,
                                     const localization::ParticleFilterParams& filter,
                                     const LocaliserParams& params)
    : params_(params), detector_(std::move(table), camera, params.detector), filter_(filter) {}

void LandmarkLocaliser::segment(const hal::FrameView& frame, const vision::ColorMap& map) {
  vision::segmentAndExtract(frame, map, labels_, regions_, {params_.min_region_px, false});
}

void LandmarkLocaliser::correct(const hal::CameraPose& lens, int64_t timestamp_us) {
  detector_.detect(regions_, lens, detections_);
  observations_.clear();
  appendObservations(detections_, observations_);
  filter_.update(observations_, detector_.landmarks(), timestamp_us);
  filter_.resample();
}

}  // namespace autochroma::perception
