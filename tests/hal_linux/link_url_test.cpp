#include "linux/link_url.hpp"

#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hal_linux/poll_wait.hpp"
#include "linux/pty_link.hpp"
#include "linux/udp_link.hpp"

namespace autochroma::hal::linux_links {
namespace {

using Kind = LinkUrl::Kind;
using test_support::bytesOf;
using test_support::waitFor;

LinkUrl parseOrFail(const std::string& url) {
  auto parsed = parseLinkUrl(url);
  EXPECT_TRUE(parsed.ok()) << url << ": " << (parsed.ok() ? "" : parsed.error());
  return parsed.ok() ? parsed.value() : LinkUrl{};
}

TEST(ParseLinkUrl, Udp) {
  const LinkUrl link = parseOrFail("udp://127.0.0.1:14550");
  EXPECT_EQ(link.kind, Kind::kUdp);
  EXPECT_EQ(link.host, "127.0.0.1");
  EXPECT_EQ(link.port, 14550);

  const LinkUrl named = parseOrFail("udp://ground-station.local:14551");
  EXPECT_EQ(named.host, "ground-station.local");
  EXPECT_EQ(named.port, 14551);
}

TEST(ParseLinkUrl, UdpDefaultsToTheMavlinkGroundStation) {
  for (const char* url : {"udp://", "udp://:14550", "udp://127.0.0.1"}) {
    const LinkUrl link = parseOrFail(url);
    EXPECT_EQ(link.kind, Kind::kUdp) << url;
    EXPECT_EQ(link.host, "127.0.0.1") << url;
    EXPECT_EQ(link.port, 14550) << url;
  }
}

TEST(ParseLinkUrl, UdpListen) {
  const LinkUrl all = parseOrFail("udp-listen://:14550");
  EXPECT_EQ(all.kind, Kind::kUdpListen);
  EXPECT_EQ(all.host, "");
  EXPECT_EQ(all.port, 14550);

  const LinkUrl loopback = parseOrFail("udp-listen://127.0.0.1:0");
  EXPECT_EQ(loopback.host, "127.0.0.1");
  EXPECT_EQ(loopback.port, 0) << "ephemeral port";
}

TEST(ParseLinkUrl, Serial) {
  const LinkUrl fast = parseOrFail("serial:/dev/ttyUSB0?baud=921600");
  EXPECT_EQ(fast.kind, Kind::kSerial);
  EXPECT_EQ(fast.path, "/dev/ttyUSB0");
  EXPECT_EQ(fast.baud, 921600);

  const LinkUrl plain = parseOrFail("serial:/dev/ttyACM0");
  EXPECT_EQ(plain.path, "/dev/ttyACM0");
  EXPECT_EQ(plain.baud, LinkUrl::kDefaultBaud);
}

TEST(ParseLinkUrl, Pty) {
  EXPECT_EQ(parseOrFail("pty").kind, Kind::kPtyPair);
  const LinkUrl existing = parseOrFail("pty:/dev/pts/7?baud=115200");
  EXPECT_EQ(existing.kind, Kind::kPtyPath);
  EXPECT_EQ(existing.path, "/dev/pts/7");
  EXPECT_EQ(existing.baud, 115200);
}

TEST(ParseLinkUrl, File) {
  const LinkUrl raw = parseOrFail("file:/tmp/out.bin");
  EXPECT_EQ(raw.kind, Kind::kFileCapture);
  EXPECT_EQ(raw.path, "/tmp/out.bin");
  EXPECT_EQ(raw.capture_format, CaptureFormat::kRaw);

  const LinkUrl tlog = parseOrFail("file:flight.tlog");
  EXPECT_EQ(tlog.capture_format, CaptureFormat::kTlog);

  const LinkUrl playback = parseOrFail("file:/tmp/out.bin?mode=read");
  EXPECT_EQ(playback.kind, Kind::kFileRead);
  EXPECT_EQ(playback.path, "/tmp/out.bin");
}

struct BadUrl {
  const char* url;
  const char* names;  // the part the error must name
};

TEST(ParseLinkUrl, BadUrlsSayWhatIsWrongOnOneLine) {
  const std::vector<BadUrl> cases{
      {"", "empty"},
      {"/dev/ttyUSB0", "no scheme"},
      {"tcp://127.0.0.1:5760", "unknown scheme 'tcp'"},
      {"udpx://1.2.3.4", "unknown scheme 'udpx'"},
      {"udp://127.0.0.1:99999", "bad port '99999'"},
      {"udp://127.0.0.1:", "bad port ''"},
      {"udp://127.0.0.1:14x", "bad port '14x'"},
      {"udp://127.0.0.1:0", "bad port '0'"},
      {"udp://127.0.0.1:-1", "bad port '-1'"},
      {"udp://bad host:14550", "bad host 'bad host'"},
      {"udp://[::1]:14550", "IPv6"},
      {"udp://127.0.0.1:14550/path", "unexpected '/path'"},
      {"udp-listen://:70000", "bad port '70000'"},
      {"serial:", "missing device path"},
      {"serial:?baud=57600", "missing device path"},
      {"serial:/dev/ttyUSB0?baud=fast", "bad baud 'fast'"},
      {"serial:/dev/ttyUSB0?baud=0", "bad baud '0'"},
      {"serial:/dev/ttyUSB0?baud=", "bad baud ''"},
      {"serial:/dev/ttyUSB0?speed=9600", "unknown option 'speed'"},
      {"serial:/dev/ttyUSB0?baud", "bad option 'baud'"},
      {"pty:", "missing device path"},
      {"pty:/dev/pts/3?baud=99999999", "bad baud '99999999'"},
      {"file:", "missing file path"},
      {"file:x.bin?mode=append", "bad mode 'append'"},
      {"file:x.tlog?mode=read", "replay:"},
  };
  for (const auto& bad : cases) {
    auto parsed = parseLinkUrl(bad.url);
    ASSERT_FALSE(parsed.ok()) << bad.url;
    const std::string& error = parsed.error();
    EXPECT_NE(error.find(bad.names), std::string::npos) << bad.url << " -> " << error;
    EXPECT_NE(error.find("'" + std::string(bad.url) + "'"), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

TEST(OpenByteLink, UdpListenAndSendRoundTrip) {
  auto listener = openByteLink("udp-listen://127.0.0.1:0");
  ASSERT_TRUE(listener.ok()) << listener.error();
  const auto* listen_udp = dynamic_cast<const UdpLink*>(listener.value().get());
  ASSERT_NE(listen_udp, nullptr);
  auto sender = openByteLink("udp://127.0.0.1:" + std::to_string(listen_udp->localPort()));
  ASSERT_TRUE(sender.ok()) << sender.error();

  ASSERT_EQ(sender.value()->write(bytesOf("hi")), 2U);
  ASSERT_TRUE(waitFor(listen_udp->fd(), POLLIN));
  std::array<uint8_t, 8> buffer{};
  EXPECT_EQ(listener.value()->read(buffer), 2U);
  EXPECT_EQ(ptySlavePath(*listener.value()), std::nullopt);
}

TEST(OpenByteLink, PtyPairThenItsSlaveByPath) {
  auto pair = openByteLink("pty");
  ASSERT_TRUE(pair.ok()) << pair.error();
  const auto slave_path = ptySlavePath(*pair.value());
  ASSERT_TRUE(slave_path.has_value());

  auto slave = openByteLink("pty:" + *slave_path + "?baud=921600");
  ASSERT_TRUE(slave.ok()) << slave.error();
  EXPECT_EQ(ptySlavePath(*slave.value()), std::nullopt) << "only a pair has a peer path";
  ASSERT_EQ(slave.value()->write(bytesOf("via url")), 7U);
  const auto* master = dynamic_cast<const PtyLink*>(pair.value().get());
  ASSERT_NE(master, nullptr);
  ASSERT_TRUE(waitFor(master->fd(), POLLIN));
  std::array<uint8_t, 16> buffer{};
  EXPECT_EQ(pair.value()->read(buffer), 7U);
}

TEST(OpenByteLink, FileTlogUsesTheInjectedClock) {
  const std::string path =
      ::testing::TempDir() + "/hal_linux_url_" + std::to_string(::getpid()) + ".tlog";
  {
    auto link = openByteLink("file:" + path, [] { return int64_t{0x0a0b}; });
    ASSERT_TRUE(link.ok()) << link.error();
    ASSERT_EQ(link.value()->write(bytesOf("F")), 1U);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string written{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(written, std::string("\0\0\0\0\0\0\x0a\x0b"
                                 "F",
                                 9));
  ::unlink(path.c_str());
}

TEST(OpenByteLink, ErrorsComeFromTheParserOrTheTransport) {
  auto bad = openByteLink("carrier-pigeon:home");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("unknown scheme 'carrier-pigeon'"), std::string::npos);

  auto missing = openByteLink("serial:/dev/ttyNoSuchAdapter?baud=57600");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("/dev/ttyNoSuchAdapter"), std::string::npos) << missing.error();
}

}  // namespace
}  // namespace autochroma::hal::linux_links
