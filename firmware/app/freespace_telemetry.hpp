// `autochroma freespace --telemetry URL`: the free-space run streamed as
// MAVLink v2 (docs/telemetry.md): HEARTBEAT with the state, Status, every
// Transition, and when the model is published the FreeSpaceModel (what a
// camera-only robot loads) and a FreeSpaceMap: P(free) over the first test
// view, in the robot's frame (row 0 farthest ahead, column 0 farthest left).
#pragma once

#include <memory>
#include <string>

#include "app/freespace_run.hpp"
#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "telemetry/image_messages.hpp"
#include "telemetry/streamer.hpp"

namespace autochroma::app {

class FreeSpaceTelemetry final : public FreeSpaceRunHook {
 public:
  static base::Expected<std::unique_ptr<FreeSpaceTelemetry>> open(const std::string& url);
  explicit FreeSpaceTelemetry(std::unique_ptr<hal::ByteLink> link);
  ~FreeSpaceTelemetry() override;

  void onStart(const hal::Clock& clock) override;
  hsm::Observer* observer() override;
  void onStep(const std::string& state_path, uint32_t state_id) override;
  void onPublish(const freespace::FreeSpaceClassifier& classifier,
                 const std::vector<freespace::LabelledView>& test_views, const cv::Mat& valid,
                 double metres_per_px) override;
  void onEnd(const FreeSpaceRun& run) override;

  // Bytes and frames sent, for the last line `freespace` prints.
  std::string summary() const;

 private:
  std::unique_ptr<hal::ByteLink> link_;
  const hal::Clock* clock_ = nullptr;
  std::unique_ptr<telemetry::Telemetry> telemetry_;
  uint32_t last_state_ = 0xFFFFFFFF;
  int64_t state_since_us_ = 0;
};

// The cells of a P(free) grid from a classifier's view: `step` bird-eye
// pixels a cell, NaN where the mirror does not see the floor.
telemetry::ProbabilityGrid freeSpaceGrid(const cv::Mat& probability, const cv::Mat& valid,
                                         double metres_per_px, int step);

}  // namespace autochroma::app
