// `autochroma run --telemetry URL`: a learning run streamed over a byte link.
// RunTelemetry is the RunHook that turns the run into telemetry (Status,
// Pose, Transitions, ColorModels, map digests, thumbnails, MapHealth and its
// alerts) and the CommandSink that turns operator commands into machine
// events. AUTO_RELEARN is the one parameter whose PARAM_SET also reaches the
// run going on (RobotContext::setAutoRelearn), not only the next.
//
// Time is the run's simulated clock: the baud-rate throttle and the rates
// follow it, so a run faster than real time still sees the link it would have
// had. After the run the remaining queue is drained on a clock of our own
// that continues from the run's end.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "app/map_health_telemetry.hpp"
#include "app/robot_params.hpp"
#include "base/expected.hpp"
#include "hal/byte_link.hpp"
#include "hal/clock.hpp"
#include "linux/throttled_link.hpp"
#include "telemetry/streamer.hpp"
#include "wire/commands.hpp"

namespace autochroma::app {

struct RunTelemetrySettings {
  // Throttle the link to this rate (8N1) and schedule for it; nullopt: the
  // link's own pace (UDP, files).
  std::optional<int> baud;
  std::optional<link::SecretKey> key;
  std::string out_dir;      // save-map writes out_dir/colormap.bin
  std::string params_path;  // loaded when it exists, saved on every PARAM_SET; "" for none
  // The operator's defaults (`run --params`, /etc/autochroma/params.txt in
  // the package): loaded first and never written; params_path, which holds
  // what PARAM_SET changed since, overrides them. "" for none.
  std::string defaults_path;
  double drain_limit_s = 60.0;  // of link time after the run, to send what is queued
  telemetry::TelemetryConfig telemetry;
};

class RunTelemetry final : public RunHook, public telemetry::CommandSink {
 public:
  // Over a link the caller opened (tests hand in a pty or a loopback).
  static base::Expected<std::unique_ptr<RunTelemetry>> over(std::unique_ptr<hal::ByteLink> link,
                                                            RunTelemetrySettings settings);
  // As the command line asks: `url` through openByteLink, `baud_text` from
  // --telemetry-baud ("" for the default: 921600 for pty and serial links,
  // none for UDP and files), a 32-byte --key-file ("" for none).
  static base::Expected<std::unique_ptr<RunTelemetry>> open(
      const std::string& url, const std::string& baud_text, const std::string& key_file,
      const std::string& out_dir, uint8_t sysid = 1, const std::string& defaults_path = "");
  ~RunTelemetry() override;

  // RunHook.
  void configure(color_learning::ColorLearningParams& params,
                 planning::PlannerWeights& weights) override;
  void onRunStart(const RunScope& scope) override;
  hsm::Observer* observer() override { return &observer_; }
  void onStep() override;
  void onRunEnd(const RunResult& result) override;

  // CommandSink.
  wire::CommandResult start() override;
  wire::CommandResult pause() override;
  wire::CommandResult resume() override;
  wire::CommandResult abort() override;
  wire::CommandResult relearnColor(int color) override;
  wire::CommandResult saveMap() override;

  telemetry::Telemetry& telemetry() { return *telemetry_; }
  const hal::Clock& clock() const { return clock_; }
  // One line on where the link goes (the pty's slave path, the rate).
  std::string banner() const;
  // Utilisation, bytes, frames and drops per kind: what `run` prints last.
  std::string summary() const;

 private:
  // The run's clock while it lives, then our own continuing from its end.
  class RunClock final : public hal::Clock {
   public:
    int64_t nowUs() const override { return source_ ? source_->nowUs() : own_.nowUs(); }
    void follow(const hal::Clock* source) { source_ = source; }
    void detach() {
      own_ = hal::ManualClock(nowUs());
      source_ = nullptr;
    }
    void advanceUs(int64_t us) { own_.advanceUs(us); }

   private:
    const hal::Clock* source_ = nullptr;
    hal::ManualClock own_;
  };

  // Follows the machine for telemetry: transitions (described with the
  // machine's names, for telemetry's TransitionSink), the search's rotation,
  // and when the map changes. What RunHook::observer() hands the run.
  class RunObserver final : public hsm::Observer {
   public:
    explicit RunObserver(RunTelemetry& owner) : owner_(owner) {}
    void onEntry(hsm::StateId state) override;
    void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId event) override;

   private:
    RunTelemetry& owner_;
  };

  explicit RunTelemetry(RunTelemetrySettings settings);
  base::Status attach(std::unique_ptr<hal::ByteLink> link);
  void publishStatus();
  void publishModels(bool force);
  void publishDigest();
  void publishMapHealth();
  // Relearn command with param1 -1: what the light broke.
  wire::CommandResult relearnChanged();
  // AUTO_RELEARN was set (LiveParamHooks).
  void onAutoRelearnSet(bool on);
  wire::CommandResult post(color_learning::EventKind event,
                           bool (*took)(const color_learning::Machine&));

  RunTelemetrySettings settings_;
  RunClock clock_;
  std::vector<std::unique_ptr<hal::ByteLink>> links_;  // innermost first
  hal::ByteLink* outer_ = nullptr;
  hal::linux_links::ThrottledLink* throttle_ = nullptr;
  std::unique_ptr<telemetry::Telemetry> telemetry_;
  RobotTunables tunables_;
  telemetry::ParamTable params_;
  RunObserver observer_{*this};
  std::optional<RunScope> scope_;
  bool finished_ = false;

  // What was last sent of each colour, to send models on change only.
  struct ModelMark {
    size_t kind = 0;
    uint64_t count = 0;
    int attempts = 0;
    bool learnt = false;
    double p_value = -2.0;
    bool operator==(const ModelMark&) const = default;
  };
  std::vector<ModelMark> sent_models_;
  bool map_dirty_ = true;
  MapHealthWatch health_watch_;
  uint32_t map_version_ = 0;
  // Searching: the heading turned through so far.
  double rotation_rad_ = 0.0;
  double last_theta_rad_ = 0.0;
  // Load and frame rate, over about a second of run time.
  std::chrono::steady_clock::time_point last_step_wall_{};
  double busy_s_ = 0.0;
  int steps_ = 0;
  int64_t window_start_us_ = 0;
  float cpu_load_ = 0.0f;
  float frame_rate_hz_ = 0.0f;
};

}  // namespace autochroma::app
