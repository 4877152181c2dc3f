// A world of worlds/ rendered as the firmware sees it, for the tests of the
// map-health monitor's evidence: rectified frames, the renderer's ground
// truth through the same rectification, and expectedPixels() of both.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/expected_pixels.hpp"
#include "sim/renderer.hpp"
#include "vision/lens_rectifier.hpp"
#include "world/configs.hpp"
#include "world/world_file.hpp"

namespace autochroma::testing {

using perception::ColorEvidence;
using perception::ExpectedPixelParams;

inline std::string worldPath(const std::string& name) {
  return std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/" + name;
}

// A world rendered as the firmware sees it: rectified frames, and the
// ground truth through the same rectification.
class RenderedWorld {
 public:
  explicit RenderedWorld(const std::string& file) {
    auto loaded = planning::loadWorldOrConfig(worldPath(file));
    if (!loaded) throw std::runtime_error(loaded.error());
    world_ = std::move(loaded).value();
    model_ = planning::toWorldModel(world_);
    camera_ = planning::cameraIntrinsics(world_);
    lens_height_ = planning::cameraHeight(world_);
    scene_ = std::make_unique<sim::Scene>(sim::buildScene(world_).value());
    renderer_ = std::make_unique<sim::Renderer>(*scene_, camera_);
    rectifier_ = std::make_unique<vision::LensRectifier>(camera_);
  }

  // Renders from `pose` with the head tilted by `tilt`: frame_ and truth_.
  void render(const hal::Pose2D& pose, double tilt_rad = -0.1) {
    // Through int64_t: a pose left of or below the origin gives a negative
    // value, which is undefined converted to unsigned directly.
    base::Random noise(static_cast<uint64_t>(
        static_cast<int64_t>(1000 * (pose.x_m + 7 * pose.y_m + 3 * pose.theta_rad))));
    renderer_->render({pose.x_m, pose.y_m, lens_height_, pose.theta_rad, tilt_rad}, noise, view_);
    frame_ = rectifier_->rectify(view_.frame);
    truth_ = rectifier_->rectifyMap(view_.truth);
    // The truth as a frame: each pixel's first byte is its colour label, so
    // expectedPixels() on it returns the truth of the pixels it picks.
    truth_frame_ = hal::Frame(frame_.width_px, frame_.height_px);
    for (size_t k = 0; k < truth_.size(); ++k)
      truth_frame_.pixels[3 * k] = truth_[k];
    lens_ = {lens_height_, 0.0, tilt_rad};
  }

  // The truth of the pixels picked from `believed`, of the frame last rendered.
  std::vector<ColorEvidence> truthOf(const hal::Pose2D& believed, double spread_m = -1,
                                     const ExpectedPixelParams& params = {}) {
    std::vector<ColorEvidence> out;
    perception::expectedPixels(model_, believed, spread_m, camera_, lens_, truth_frame_.view(),
                               params, out);
    return out;
  }
  std::vector<ColorEvidence> pixelsOf(const hal::Pose2D& believed,
                                      const ExpectedPixelParams& params = {}) {
    std::vector<ColorEvidence> out;
    perception::expectedPixels(model_, believed, -1, camera_, lens_, frame_.view(), params, out);
    return out;
  }

  const planning::WorldModel& model() const { return model_; }
  const world::World& world() const { return world_; }
  sim::Renderer& renderer() { return *renderer_; }
  hal::Frame& frame() { return frame_; }
  const hal::CameraIntrinsics& camera() const { return camera_; }
  const hal::CameraPose& lens() const { return lens_; }

 private:
  world::World world_;
  planning::WorldModel model_;
  hal::CameraIntrinsics camera_;
  double lens_height_ = 0.18;
  std::unique_ptr<sim::Scene> scene_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<vision::LensRectifier> rectifier_;
  sim::RenderedView view_;
  hal::Frame frame_;
  std::vector<uint8_t> truth_;
  hal::Frame truth_frame_;
  hal::CameraPose lens_;
};

}  // namespace autochroma::testing
