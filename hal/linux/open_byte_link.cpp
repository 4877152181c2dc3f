// openByteLink(): from a parsed LinkUrl to an open transport.
#include "linux/file_link.hpp"
#include "linux/link_url.hpp"
#include "linux/pty_link.hpp"
#include "linux/serial_link.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::hal::linux_links {
namespace {

using LinkResult = base::Expected<std::unique_ptr<hal::ByteLink>>;

// Expected<unique_ptr<Concrete>> to Expected<unique_ptr<ByteLink>>.
template <typename Link>
LinkResult upcast(base::Expected<std::unique_ptr<Link>> opened) {
  if (!opened) return base::Error{opened.error()};
  return std::unique_ptr<hal::ByteLink>(std::move(opened).value());
}

}  // namespace

LinkResult openByteLink(const std::string& url, const UnixTimeUs& unix_time_us) {
  auto parsed = parseLinkUrl(url);
  if (!parsed) return base::Error{parsed.error()};
  const LinkUrl& link = parsed.value();
  switch (link.kind) {
    case LinkUrl::Kind::kUdp:
      return upcast(UdpLink::sendTo(link.host, link.port));
    case LinkUrl::Kind::kUdpListen:
      return upcast(UdpLink::listenOn(link.host, link.port));
    case LinkUrl::Kind::kSerial:
      return upcast(SerialLink::open(link.path, link.baud));
    case LinkUrl::Kind::kPtyPair:
      return upcast(PtyLink::openPair());
    case LinkUrl::Kind::kPtyPath:
      return upcast(PtyLink::openPath(link.path, link.baud));
    case LinkUrl::Kind::kFileCapture:
      return upcast(FileCaptureLink::create(link.path, link.capture_format, unix_time_us));
    case LinkUrl::Kind::kFileRead:
      return upcast(FileReadLink::open(link.path));
  }
  return base::Error{"link URL '" + url + "': unhandled kind"};
}

std::optional<std::string> ptySlavePath(const hal::ByteLink& link) {
  const auto* pty = dynamic_cast<const PtyLink*>(&link);
  if (pty == nullptr || !pty->isMaster()) return std::nullopt;
  return pty->slavePath();
}

}  // namespace autochroma::hal::linux_links
