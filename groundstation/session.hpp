// One ground-station session: the links (or a replay), the fleet of vehicles
// decoded from them, and the outgoing side (each vehicle's commands and
// parameters), wired together. The headless loop and the dashboard both
// drive it; neither knows the pieces.
//
// Every link (each robot's, each --forward endpoint) is an endpoint of one
// link::Router: each frame a link accepts is routed (forwarded byte for byte
// where MAVLink routing says, never back where it came from, never twice), and
// what is not a duplicate feeds the fleet. Our own commands go where the
// router has heard their target.
//
// One vehicle at a time is selected: the dashboard shows it, and commands and
// parameters from the keys go to it. Until a key picks another, it is the
// first vehicle heard from.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "groundstation/command_sender.hpp"
#include "groundstation/fleet.hpp"
#include "groundstation/links.hpp"
#include "groundstation/options.hpp"
#include "groundstation/param_client.hpp"
#include "groundstation/recorder.hpp"
#include "groundstation/replay_source.hpp"
#include "hal/clock.hpp"
#include "link/router.hpp"

namespace autochroma::groundstation {

class Session {
 public:
  // `wall` must outlive the session.
  static base::Expected<std::unique_ptr<Session>> open(const Options& options,
                                                       const hal::Clock& wall);
  ~Session();

  // Reads every link (or the replay), advances retries and link health.
  // Returns bytes or records taken in.
  size_t pump();

  ReplaySource* replay() { return replay_.get(); }
  // nullptr for a replay.
  LinkSet* links() { return links_.get(); }
  Fleet& fleet() { return *fleet_; }
  const Fleet& fleet() const { return *fleet_; }

  // The selected vehicle; nullptr before any is heard.
  Vehicle* selected();
  const Vehicle* selected() const;
  // Its place in fleet().vehicles(), or -1.
  int selectedIndex() const;
  void selectNext();
  // By place in the list (0-based); false when there is none there.
  bool selectIndex(size_t index);
  bool selectSysid(uint8_t sysid);

  // The selected vehicle's state, or an empty one.
  const VehicleState& state() const;
  // The selected vehicle's; nullptr before any is heard.
  CommandSender* commands();
  ParamClient* params();
  // Sends to the selected vehicle; false when there is none.
  bool send(Command command, int color = 0);

  const link::Router& router() const { return router_; }
  TlogRecorder* recorder() { return recorder_.get(); }
  bool signing() const { return identity_.signing(); }
  uint8_t sysid() const { return options_.sysid; }
  int64_t nowUs() const;
  // For the header: the replay's position, or the links.
  std::string describe() const;
  std::vector<int> pollFds() const;
  // A replay at its end; live links never finish.
  bool finished() const;

  // Listeners that must survive a replay's restart (headless JSON).
  void addListener(DecodeListener* listener);
  base::Status finish();

 private:
  Session(const Options& options, std::optional<link::SecretKey> key, const hal::Clock& wall);
  void startFleet();
  // A frame accepted on endpoint `from` at now_us.
  void onFrame(const link::FrameView& frame, EndpointId from, int64_t now_us);
  bool sendToSystem(uint8_t sysid, const link::FrameBytes& frame);
  void refreshLinkErrors();

  // Replayed bytes: one parser, as one link.
  class ReplayFeed final : public ByteSink {
   public:
    explicit ReplayFeed(Session& session) : session_(session) {}
    void feed(std::span<const uint8_t> bytes, int64_t now_us) override;
    void tick(int64_t now_us) override;
    link::FrameParser parser;

   private:
    Session& session_;
  };

  Options options_;
  std::optional<link::SecretKey> key_;
  const hal::Clock& wall_;
  std::unique_ptr<link::Verifier> verifier_;
  GroundIdentity identity_;
  link::Router router_;
  std::unique_ptr<LinkSet> links_;
  std::unique_ptr<ReplaySource> replay_;
  std::unique_ptr<ReplayFeed> replay_feed_;
  std::unique_ptr<Fleet> fleet_;
  std::unique_ptr<TlogRecorder> recorder_;
  bool recording_ = true;  // off while a restarted replay goes over old ground
  std::vector<DecodeListener*> extra_listeners_;
  std::optional<uint8_t> selected_sysid_;
  VehicleState empty_;
};

}  // namespace autochroma::groundstation
