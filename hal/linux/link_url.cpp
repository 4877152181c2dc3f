#include "linux/link_url.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <utility>

namespace autochroma::hal::linux_links {
namespace {

constexpr int kMinBaud = 50;
constexpr int kMaxBaud = 4'000'000;

constexpr std::string_view kUdpPrefix = "udp://";
constexpr std::string_view kUdpListenPrefix = "udp-listen://";

class UrlParser {
 public:
  explicit UrlParser(std::string_view url) : url_(url) {}

  base::Expected<LinkUrl> parse() {
    if (url_.empty()) return fail("empty; expected udp://, udp-listen://, serial:, pty or file:");
    if (url_.starts_with(kUdpListenPrefix)) {
      return parseUdp(LinkUrl::Kind::kUdpListen, url_.substr(kUdpListenPrefix.size()));
    }
    if (url_.starts_with(kUdpPrefix)) {
      return parseUdp(LinkUrl::Kind::kUdp, url_.substr(kUdpPrefix.size()));
    }
    if (url_ == "pty") return LinkUrl{.kind = LinkUrl::Kind::kPtyPair};
    const size_t colon = url_.find(':');
    if (colon == std::string_view::npos) {
      return fail("no scheme; expected udp://, udp-listen://, serial:, pty or file:");
    }
    const std::string_view scheme = url_.substr(0, colon);
    const std::string_view rest = url_.substr(colon + 1);
    if (scheme == "serial") return parseDevice(LinkUrl::Kind::kSerial, rest);
    if (scheme == "pty") return parseDevice(LinkUrl::Kind::kPtyPath, rest);
    if (scheme == "file") return parseFile(rest);
    return fail("unknown scheme '" + std::string(scheme) +
                "'; expected udp, udp-listen, serial, pty or file");
  }

 private:
  base::Error fail(const std::string& what) const {
    return base::Error{"link URL '" + std::string(url_) + "': " + what};
  }

  // [HOST][:PORT], nothing after.
  base::Expected<LinkUrl> parseUdp(LinkUrl::Kind kind, std::string_view authority) {
    LinkUrl link{.kind = kind, .port = LinkUrl::kDefaultUdpPort};
    if (authority.starts_with('[')) return fail("IPv6 hosts are not supported");
    if (const size_t bad = authority.find_first_of("/?#"); bad != std::string_view::npos) {
      return fail("unexpected '" + std::string(authority.substr(bad)) + "' after host:port");
    }
    const size_t colon = authority.rfind(':');
    const std::string_view host = authority.substr(0, colon);
    const bool host_ok = std::all_of(host.begin(), host.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '.' || c == '-';
    });
    if (!host_ok) return fail("bad host '" + std::string(host) + "'");
    link.host = host.empty() && kind == LinkUrl::Kind::kUdp ? "127.0.0.1" : std::string(host);
    if (colon != std::string_view::npos) {
      const std::string_view port_text = authority.substr(colon + 1);
      const auto port = parseNumber(port_text, 0, 65535);
      if (!port) return fail("bad port '" + std::string(port_text) + "' (expected 0-65535)");
      if (*port == 0 && kind == LinkUrl::Kind::kUdp) {
        return fail("bad port '0': a target needs a port");
      }
      link.port = static_cast<uint16_t>(*port);
    }
    return link;
  }

  // PATH[?baud=N]
  base::Expected<LinkUrl> parseDevice(LinkUrl::Kind kind, std::string_view rest) {
    LinkUrl link{.kind = kind};
    const auto [path, query] = splitQuery(rest);
    if (path.empty()) return fail("missing device path");
    link.path = std::string(path);
    auto options = parseOptions(
        query, [&](std::string_view key, std::string_view value) -> std::optional<base::Error> {
          if (key != "baud")
            return fail("unknown option '" + std::string(key) + "' (expected baud)");
          const auto baud = parseNumber(value, kMinBaud, kMaxBaud);
          if (!baud) {
            return fail("bad baud '" + std::string(value) + "' (expected " +
                        std::to_string(kMinBaud) + "-" + std::to_string(kMaxBaud) + ")");
          }
          link.baud = *baud;
          return std::nullopt;
        });
    if (!options) return base::Error{options.error()};
    return link;
  }

  // PATH[?mode=read|write]
  base::Expected<LinkUrl> parseFile(std::string_view rest) {
    LinkUrl link{.kind = LinkUrl::Kind::kFileCapture};
    const auto [path, query] = splitQuery(rest);
    if (path.empty()) return fail("missing file path");
    link.path = std::string(path);
    if (path.ends_with(".tlog")) link.capture_format = CaptureFormat::kTlog;
    auto options = parseOptions(
        query, [&](std::string_view key, std::string_view value) -> std::optional<base::Error> {
          if (key != "mode")
            return fail("unknown option '" + std::string(key) + "' (expected mode)");
          if (value == "read") {
            link.kind = LinkUrl::Kind::kFileRead;
          } else if (value != "write") {
            return fail("bad mode '" + std::string(value) + "' (expected read or write)");
          }
          return std::nullopt;
        });
    if (!options) return base::Error{options.error()};
    if (link.kind == LinkUrl::Kind::kFileRead && link.capture_format == CaptureFormat::kTlog) {
      return fail("mode=read plays raw captures only; a .tlog is replayed with replay:");
    }
    return link;
  }

  static std::pair<std::string_view, std::string_view> splitQuery(std::string_view rest) {
    const size_t mark = rest.find('?');
    if (mark == std::string_view::npos) return {rest, {}};
    return {rest.substr(0, mark), rest.substr(mark + 1)};
  }

  // key=value&key=value; `apply` checks one option and returns its error, if any.
  template <typename Apply>
  base::Status parseOptions(std::string_view query, Apply apply) {
    while (!query.empty()) {
      const size_t amp = query.find('&');
      const std::string_view option = query.substr(0, amp);
      query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
      const size_t equals = option.find('=');
      if (equals == std::string_view::npos) {
        return fail("bad option '" + std::string(option) + "' (expected key=value)");
      }
      if (auto error = apply(option.substr(0, equals), option.substr(equals + 1))) {
        return std::move(*error);
      }
    }
    return base::Ok{};
  }

  static std::optional<int> parseNumber(std::string_view text, int min, int max) {
    int value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, error] = std::from_chars(text.data(), end, value);
    if (text.empty() || error != std::errc{} || stop != end || value < min || value > max) {
      return std::nullopt;
    }
    return value;
  }

  std::string_view url_;
};

}  // namespace

base::Expected<LinkUrl> parseLinkUrl(std::string_view url) {
  return UrlParser(url).parse();
}

}  // namespace autochroma::hal::linux_links
