// `autochroma freespace --telemetry URL`: the free-space run streamed as
// MAVLink v2 (docs/telemetry.md): HEARTBEAT with the state, Status, every
// Transition, and when the model is published the FreeSpaceModel (what a
// camera-only robot loads) and a FreeSpaceMap: the test views classified by
// that model and fused into one grid in the odometry frame
// (app/fused_map_message.hpp), with P(free), P(obstacle) and the robot's pose.
//
// It serves the robot's parameter table (app/robot_params.hpp) and persists it
// in OUT/params.txt; FS_HIST_BINS, FS_GMM_COMP and FS_THETA are the trainer's
// bins, components and Theta. They start at the command line's values; a
// params.txt, when there is one, overrides those, and a PARAM_SET is saved at
// once and trains the next run (this one is built already).
#pragma once

#include <memory>
#include <string>

#include "app/freespace_run.hpp"
#include "app/robot_params.hpp"
#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "hsm/machine.hpp"
#include "telemetry/param_table.hpp"
#include "telemetry/streamer.hpp"
#include "wire/image_messages.hpp"

namespace autochroma::app {

class FreeSpaceTelemetry final : public FreeSpaceRunHook {
 public:
  // `out_dir` holds params.txt ("" for no parameter file); a malformed one
  // is an error naming file:line.
  static base::Expected<std::unique_ptr<FreeSpaceTelemetry>> open(const std::string& url,
                                                                  const std::string& out_dir = "");
  // `params_path` as for open(); it is loaded by loadParams().
  explicit FreeSpaceTelemetry(std::unique_ptr<hal::ByteLink> link, std::string params_path = "");
  ~FreeSpaceTelemetry() override;

  base::Status loadParams();
  telemetry::ParamTable& params() { return params_; }

  void configure(freespace::TrainerSettings& settings) override;
  void onStart(const hal::Clock& clock) override;
  hsm::Observer* observer() override;
  void onStep(const std::string& state_path, uint32_t state_id) override;
  void onPublish(const freespace::FreeSpaceClassifier& classifier,
                 const std::vector<freespace::LabelledView>& test_views, const cv::Mat& valid,
                 double metres_per_px) override;
  void onEnd(const FreeSpaceRun& run) override;
  void onLaserFault(const std::string& reason) override;

  // Bytes and frames sent, for the last line `freespace` prints.
  std::string summary() const;

 private:
  // The machine's transitions, named from free_space::states(), for
  // telemetry's TransitionSink: what observer() hands the run.
  class TransitionAdapter final : public hsm::Observer {
   public:
    explicit TransitionAdapter(FreeSpaceTelemetry& owner) : owner_(owner) {}
    void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId event) override;

   private:
    FreeSpaceTelemetry& owner_;
  };

  std::unique_ptr<hal::ByteLink> link_;
  std::string params_path_;
  bool params_loaded_ = false;  // from params_path_, which then overrides the command line
  RobotTunables tunables_;
  telemetry::ParamTable params_;
  const hal::Clock* clock_ = nullptr;
  std::unique_ptr<telemetry::Telemetry> telemetry_;
  TransitionAdapter transitions_{*this};
  uint32_t last_state_ = 0xFFFFFFFF;
  int64_t state_since_us_ = 0;
};

}  // namespace autochroma::app
