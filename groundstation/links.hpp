// The ground station's live links (issue 29): every URL on the command line,
// the robots' links and the --forward endpoints, opened through hal/linux.
// Each link is split into endpoints, one per peer: a udp-listen port has one
// endpoint per sender address (UdpListener), so replies go to that robot and
// not to the last one heard; any other link is one endpoint. Each endpoint
// has its own FrameParser: bytes of two peers must never meet in one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "groundstation/fleet.hpp"
#include "hal/byte_link.hpp"
#include "link/parser.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::groundstation {

struct Endpoint {
  EndpointId id = 0;
  std::string description;  // "pty /dev/pts/4", "udp 127.0.0.1:40312 on :14550"
  bool forward = false;     // from --forward
  hal::ByteLink* link = nullptr;
  link::FrameParser parser;
  uint64_t frames_in = 0;
  uint64_t frames_out = 0;      // whole frames written
  uint64_t frames_refused = 0;  // a full buffer, no peer yet
  std::optional<int64_t> last_heard_us;
};

// A URL as opened, for the headless LINK lines and the header.
struct OpenedLink {
  std::string url;
  std::string description;
  bool forward = false;
  std::optional<uint16_t> udp_port;  // what a robot sends to
  std::optional<std::string> pty;    // the slave path a robot opens
};

class LinkSet {
 public:
  using OnFrame = std::function<void(const link::FrameView& frame, Endpoint& from)>;
  using OnEndpoint = std::function<void(Endpoint& endpoint)>;

  // `verifier` (may be nullptr) checks signed frames on every endpoint.
  explicit LinkSet(link::Verifier* verifier) : verifier_(verifier) {}
  ~LinkSet();
  LinkSet(const LinkSet&) = delete;
  LinkSet& operator=(const LinkSet&) = delete;

  // Errors name the URL ("--forward" when `forward`).
  base::Status open(const std::string& url, bool forward);
  // Called for each endpoint as it appears (a link at open, a UDP peer when first heard).
  void onNewEndpoint(OnEndpoint callback) { on_endpoint_ = std::move(callback); }

  // Reads what has arrived on every link (bounded per call, so a flood cannot
  // starve the screen), handing each accepted frame over; returns bytes read.
  size_t pump(int64_t now_us, const OnFrame& on_frame);
  // Writes one whole frame to an endpoint.
  bool send(EndpointId id, std::span<const uint8_t> frame);

  std::vector<int> pollFds() const;
  const std::vector<OpenedLink>& opened() const { return opened_; }
  const std::vector<std::unique_ptr<Endpoint>>& endpoints() const { return endpoints_; }
  Endpoint* endpoint(EndpointId id);

 private:
  struct Port {
    bool forward = false;
    std::string description;
    std::unique_ptr<hal::ByteLink> link;                      // any link but udp-listen
    std::unique_ptr<hal::linux_links::UdpListener> listener;  // udp-listen
  };
  Endpoint& addEndpoint(hal::ByteLink* link, std::string description, bool forward);

  link::Verifier* verifier_;
  std::vector<Port> ports_;
  std::vector<OpenedLink> opened_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  OnEndpoint on_endpoint_;
  std::vector<uint8_t> buffer_ = std::vector<uint8_t>(1u << 16);
};

}  // namespace autochroma::groundstation
