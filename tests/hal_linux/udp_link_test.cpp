#include "linux/udp_link.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "hal_linux/poll_wait.hpp"

namespace autochroma::hal::linux_links {
namespace {

using test_support::bytesOf;
using test_support::waitFor;

// Every test binds 127.0.0.1 on an ephemeral port: no fixed port can clash
// with another test run or a ground station on the same machine.
std::unique_ptr<UdpLink> listenOnLoopback() {
  auto link = UdpLink::listenOn("127.0.0.1", 0);
  EXPECT_TRUE(link.ok()) << (link.ok() ? "" : link.error());
  return link.ok() ? std::move(link).value() : nullptr;
}

std::unique_ptr<UdpLink> sendToLoopback(uint16_t port) {
  auto link = UdpLink::sendTo("127.0.0.1", port);
  EXPECT_TRUE(link.ok()) << (link.ok() ? "" : link.error());
  return link.ok() ? std::move(link).value() : nullptr;
}

std::string receive(UdpLink& link, size_t buffer_size = 2048) {
  if (!waitFor(link.fd(), POLLIN)) return "<timeout>";
  std::vector<uint8_t> buffer(buffer_size);
  const size_t n = link.read(buffer);
  return {reinterpret_cast<const char*>(buffer.data()), n};
}

TEST(UdpLink, RoundTripBetweenSenderAndListener) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  ASSERT_NE(listener->localPort(), 0);
  auto sender = sendToLoopback(listener->localPort());
  ASSERT_NE(sender, nullptr);
  ASSERT_NE(sender->localPort(), 0) << "bound before the first send";

  EXPECT_EQ(sender->write(bytesOf("ping")), 4U);
  EXPECT_EQ(receive(*listener), "ping");
  ASSERT_TRUE(listener->peer().has_value());
  EXPECT_EQ(formatAddress(*listener->peer()), "127.0.0.1:" + std::to_string(sender->localPort()));

  EXPECT_EQ(listener->write(bytesOf("pong")), 4U);
  EXPECT_EQ(receive(*sender), "pong");
}

TEST(UdpLink, ListenerRefusesToWriteBeforeHearingFromAnyone) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  EXPECT_EQ(listener->write(bytesOf("hello?")), 0U);
  EXPECT_EQ(listener->datagramsRefused(), 1U);
  EXPECT_TRUE(listener->isOpen());
}

TEST(UdpLink, ListenerRepliesToTheLastPeerHeardFrom) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  auto first = sendToLoopback(listener->localPort());
  auto second = sendToLoopback(listener->localPort());
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);

  ASSERT_EQ(first->write(bytesOf("a")), 1U);
  EXPECT_EQ(receive(*listener), "a");
  ASSERT_EQ(second->write(bytesOf("b")), 1U);
  EXPECT_EQ(receive(*listener), "b");
  ASSERT_EQ(listener->write(bytesOf("to-second")), 9U);
  EXPECT_EQ(receive(*second), "to-second");

  // Loopback delivers in order, so had "to-second" gone to the first sender
  // it would be read before this reply.
  ASSERT_EQ(first->write(bytesOf("c")), 1U);
  EXPECT_EQ(receive(*listener), "c");
  ASSERT_EQ(listener->write(bytesOf("to-first")), 8U);
  EXPECT_EQ(receive(*first), "to-first");
}

TEST(UdpLink, EachWriteIsOneDatagramAndReadsConcatenate) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  auto sender = sendToLoopback(listener->localPort());
  ASSERT_NE(sender, nullptr);
  ASSERT_EQ(sender->write(bytesOf("one")), 3U);
  ASSERT_EQ(sender->write(bytesOf("two")), 3U);
  // Loopback sendto() queues at the receiver before it returns, so both are there.
  EXPECT_EQ(receive(*listener), "onetwo");
}

TEST(UdpLink, DatagramLargerThanTheReadBufferIsNotTruncated) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  auto sender = sendToLoopback(listener->localPort());
  ASSERT_NE(sender, nullptr);
  std::string frame(1000, '\0');
  for (size_t i = 0; i < frame.size(); ++i)
    frame[i] = static_cast<char>('a' + i % 26);
  ASSERT_EQ(sender->write(bytesOf(frame)), frame.size());

  ASSERT_TRUE(waitFor(listener->fd(), POLLIN));
  std::string received;
  std::array<uint8_t, 100> small{};
  for (size_t n = listener->read(small); n > 0; n = listener->read(small)) {
    received.append(reinterpret_cast<const char*>(small.data()), n);
  }
  EXPECT_EQ(received, frame);
}

TEST(UdpLink, OversizedDatagramIsRefused) {
  auto sender = sendToLoopback(9);  // never sent: refused before sendto
  ASSERT_NE(sender, nullptr);
  const std::vector<uint8_t> too_big(UdpLink::kMaxDatagramBytes + 1);
  EXPECT_EQ(sender->write(too_big), 0U);
  EXPECT_EQ(sender->datagramsRefused(), 1U);
}

TEST(UdpLink, PortInUseIsAClearError) {
  auto listener = listenOnLoopback();
  ASSERT_NE(listener, nullptr);
  auto clash = UdpLink::listenOn("127.0.0.1", listener->localPort());
  ASSERT_FALSE(clash.ok());
  EXPECT_NE(clash.error().find("cannot bind"), std::string::npos) << clash.error();
}

}  // namespace
}  // namespace autochroma::hal::linux_links
