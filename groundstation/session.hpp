// One ground-station session: a source, the decoder and the vehicle state it
// fills, and the outgoing side (commands, parameters), wired together. The
// headless loop and the dashboard both drive it; neither knows the pieces.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "groundstation/command_sender.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/options.hpp"
#include "groundstation/param_client.hpp"
#include "groundstation/recorder.hpp"
#include "groundstation/replay_source.hpp"
#include "groundstation/source.hpp"
#include "hal/clock.hpp"

namespace autochroma::groundstation {

class Session {
 public:
  // `wall` must outlive the session.
  static base::Expected<std::unique_ptr<Session>> open(const Options& options,
                                                       const hal::Clock& wall);

  // Reads the source, advances retries and link health. Returns bytes or
  // records taken in.
  size_t pump();

  Source& source() { return *source_; }
  ReplaySource* replay() { return replay_; }
  LiveSource* live() { return live_; }
  VehicleState& state() { return *state_; }
  const VehicleState& state() const { return *state_; }
  CommandSender& commands() { return commands_; }
  ParamClient& params() { return params_; }
  TlogRecorder* recorder() { return recorder_.get(); }
  bool signing() const { return identity_.signing(); }
  int64_t nowUs() const { return source_->nowUs(); }

  // Listeners that must survive a replay's restart (headless JSON).
  void addListener(DecodeListener* listener);
  void send(Command command, int color = 0);
  base::Status finish();

 private:
  Session(const Options& options, std::optional<link::SecretKey> key);
  void startDecoder();

  // Commands and parameters are built before the source is open.
  class SourceOut final : public FrameOut {
   public:
    bool send(const link::FrameBytes& frame) override {
      return source != nullptr && source->out().send(frame);
    }
    Source* source = nullptr;
  };

  Options options_;
  std::optional<link::SecretKey> key_;
  SourceOut out_;
  std::unique_ptr<Source> source_;
  ReplaySource* replay_ = nullptr;
  LiveSource* live_ = nullptr;
  GroundIdentity identity_;
  std::unique_ptr<VehicleState> state_;
  std::unique_ptr<TelemetryDecoder> decoder_;
  CommandSender commands_;
  ParamClient params_;
  std::unique_ptr<TlogRecorder> recorder_;
  std::vector<DecodeListener*> extra_listeners_;
};

}  // namespace autochroma::groundstation
