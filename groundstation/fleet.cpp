#include "groundstation/fleet.hpp"

#include <algorithm>

namespace autochroma::groundstation {
namespace {
constexpr uint8_t kMavTypeGcs = 6;  // MAV_TYPE_GCS
}

Vehicle::Vehicle(uint8_t sysid, link::Sender& sender, const SendToSystem& send_to)
    : sysid_(sysid),
      decoder_(state_),
      out_(sysid, send_to),
      commands_(sender, out_, CommandConfig{.target_system = sysid}),
      params_(sender, out_, ParamClientConfig{.target_system = sysid}) {
  decoder_.addListener(&commands_);
  decoder_.addListener(&params_);
}

void Vehicle::heardOn(EndpointId endpoint) {
  const auto at = std::lower_bound(heard_on_.begin(), heard_on_.end(), endpoint);
  if (at == heard_on_.end() || *at != endpoint) heard_on_.insert(at, endpoint);
}

Fleet::Fleet(link::Sender& sender, SendToSystem send_to, DecoderOptions options)
    : sender_(sender), send_to_(std::move(send_to)), options_(options) {}

void Fleet::addListener(DecodeListener* listener) {
  listeners_.push_back(listener);
  for (auto& v : vehicles_)
    v->decoder().addListener(listener);
}

bool Fleet::isVehicleMessage(const link::FrameView& frame) {
  switch (frame.msgid()) {
    case link::Heartbeat::kId: {
      const auto hb = link::decodeMessage<link::Heartbeat>(frame);
      return hb && hb.value().type != kMavTypeGcs;
    }
    case link::StatusText::kId:
    case link::ParamValue::kId:
    case link::CommandAck::kId:
    case link::Tunnel::kId:
      return true;
    default:
      return false;
  }
}

Vehicle* Fleet::find(uint8_t sysid) {
  const auto at = std::lower_bound(vehicles_.begin(), vehicles_.end(), sysid,
                                   [](const auto& v, uint8_t id) { return v->sysid() < id; });
  return at != vehicles_.end() && (*at)->sysid() == sysid ? at->get() : nullptr;
}

void Fleet::take(const link::FrameView& frame, EndpointId from, int64_t now_us) {
  // Our own traffic echoed back (a shared bus, a router) is not a vehicle.
  if (frame.sysid() == sender_.sysid()) return;
  Vehicle* v = find(frame.sysid());
  if (v == nullptr) {
    if (!isVehicleMessage(frame) || vehicles_.size() >= kMaxVehicles) return;
    auto fresh = std::make_unique<Vehicle>(frame.sysid(), sender_, send_to_);
    for (DecodeListener* l : listeners_)
      fresh->decoder().addListener(l);
    v = fresh.get();
    const auto at = std::lower_bound(vehicles_.begin(), vehicles_.end(), frame.sysid(),
                                     [](const auto& x, uint8_t id) { return x->sysid() < id; });
    vehicles_.insert(at, std::move(fresh));
  }
  v->heardOn(from);
  v->decoder().take(frame, now_us);
  if (v->state().compid) v->commands().setTarget(v->sysid(), *v->state().compid);
}

void Fleet::tick(int64_t now_us) {
  for (auto& v : vehicles_) {
    v->decoder().tick(now_us);
    v->commands().tick(now_us);
    v->params().tick(now_us);
  }
}

std::optional<int64_t> Fleet::lastHeardUs() const {
  std::optional<int64_t> last;
  for (const auto& v : vehicles_) {
    const auto& heard = v->state().link.last_heard_us;
    if (heard && (!last || *heard > *last)) last = heard;
  }
  return last;
}

}  // namespace autochroma::groundstation
