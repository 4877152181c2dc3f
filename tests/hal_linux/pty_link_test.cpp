#include "linux/pty_link.hpp"

#include <gtest/gtest.h>
#include <poll.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal_linux/poll_wait.hpp"

namespace autochroma::hal::linux_links {
namespace {

using test_support::bytesOf;
using test_support::waitFor;

std::unique_ptr<PtyLink> openPairOrDie() {
  auto pair = PtyLink::openPair();
  EXPECT_TRUE(pair.ok()) << (pair.ok() ? "" : pair.error());
  return pair.ok() ? std::move(pair).value() : nullptr;
}

std::unique_ptr<PtyLink> openSlave(const PtyLink& master) {
  auto slave = PtyLink::openPath(master.slavePath(), 115200);
  EXPECT_TRUE(slave.ok()) << (slave.ok() ? "" : slave.error());
  return slave.ok() ? std::move(slave).value() : nullptr;
}

// Every byte value, in an order with no short period, so that a dropped,
// duplicated or swapped byte cannot go unnoticed.
std::vector<uint8_t> pattern(size_t size, uint32_t seed) {
  std::vector<uint8_t> bytes(size);
  uint32_t state = seed;
  for (auto& byte : bytes) {
    state = state * 1664525U + 1013904223U;
    byte = static_cast<uint8_t>(state >> 24);
  }
  return bytes;
}

// Reads from `link` until `expected` has arrived, waiting with poll().
std::string readExactly(PtyLink& link, size_t expected) {
  std::string received;
  std::array<uint8_t, 256> buffer{};
  while (received.size() < expected && waitFor(link.fd(), POLLIN)) {
    const size_t n = link.read(buffer);
    received.append(reinterpret_cast<const char*>(buffer.data()), n);
    if (n == 0 && !link.isOpen()) break;
  }
  return received;
}

// Reads from a master until it reports the slave gone; returns what it read.
std::string drainUntilDisconnect(PtyLink& master) {
  std::string received;
  std::array<uint8_t, 256> buffer{};
  while (master.isOpen() && waitFor(master.fd(), POLLIN)) {
    const size_t n = master.read(buffer);
    received.append(reinterpret_cast<const char*>(buffer.data()), n);
  }
  return received;
}

TEST(PtyLink, PairExposesASlavePath) {
  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  EXPECT_TRUE(master->isMaster());
  EXPECT_TRUE(master->isOpen());
  EXPECT_EQ(master->slavePath().rfind("/dev/pts/", 0), 0U) << master->slavePath();
}

TEST(PtyLink, MegabyteBothWaysWithoutLossOrReordering) {
  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  auto slave = openSlave(*master);
  ASSERT_NE(slave, nullptr);

  constexpr size_t kBytes = 1 << 20;
  const std::vector<uint8_t> to_slave = pattern(kBytes, 1);
  const std::vector<uint8_t> to_master = pattern(kBytes, 2);
  std::vector<uint8_t> at_slave;
  std::vector<uint8_t> at_master;
  size_t sent_to_slave = 0;
  size_t sent_to_master = 0;
  std::array<uint8_t, 4096> buffer{};

  auto transfer = [&](PtyLink& from, const std::vector<uint8_t>& data, size_t& sent) {
    const size_t chunk = std::min<size_t>(4096, data.size() - sent);
    sent += from.write(std::span(data).subspan(sent, chunk));
  };
  auto collect = [&](PtyLink& to, std::vector<uint8_t>& received) {
    const size_t n = to.read(buffer);
    received.insert(received.end(), buffer.begin(), buffer.begin() + static_cast<ptrdiff_t>(n));
  };

  while (at_slave.size() < kBytes || at_master.size() < kBytes) {
    std::array<pollfd, 2> fds{{{.fd = master->fd(), .events = POLLIN, .revents = 0},
                               {.fd = slave->fd(), .events = POLLIN, .revents = 0}}};
    if (sent_to_slave < kBytes) fds[0].events |= POLLOUT;
    if (sent_to_master < kBytes) fds[1].events |= POLLOUT;
    ASSERT_GT(::poll(fds.data(), fds.size(), test_support::kPollTimeoutMs), 0)
        << "stalled: slave has " << at_slave.size() << ", master has " << at_master.size();
    ASSERT_EQ(fds[0].revents & (POLLERR | POLLHUP), 0);
    ASSERT_EQ(fds[1].revents & (POLLERR | POLLHUP), 0);
    if ((fds[0].revents & POLLOUT) != 0) transfer(*master, to_slave, sent_to_slave);
    if ((fds[1].revents & POLLOUT) != 0) transfer(*slave, to_master, sent_to_master);
    if ((fds[0].revents & POLLIN) != 0) collect(*master, at_master);
    if ((fds[1].revents & POLLIN) != 0) collect(*slave, at_slave);
    ASSERT_LE(at_slave.size(), kBytes);
    ASSERT_LE(at_master.size(), kBytes);
  }
  EXPECT_TRUE(at_slave == to_slave);
  EXPECT_TRUE(at_master == to_master);
}

TEST(PtyLink, BytesWrittenBeforeTheSlaveOpensWaitForIt) {
  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  EXPECT_EQ(master->write(bytesOf("early")), 5U);
  auto slave = openSlave(*master);
  ASSERT_NE(slave, nullptr);
  EXPECT_EQ(readExactly(*slave, 5), "early");
}

TEST(PtyLink, MasterSeesSlaveCloseThenRecoversWhenItReopens) {
  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  auto slave = openSlave(*master);
  ASSERT_NE(slave, nullptr);

  ASSERT_EQ(slave->write(bytesOf("last words")), 10U);
  slave.reset();
  // What the slave wrote before closing still arrives, then the disconnect.
  EXPECT_EQ(drainUntilDisconnect(*master), "last words");
  EXPECT_FALSE(master->isOpen());
  std::array<uint8_t, 16> buffer{};
  EXPECT_EQ(master->read(buffer), 0U);
  EXPECT_EQ(master->write(bytesOf("nobody")), 0U) << "no slave: nothing may be queued";

  slave = openSlave(*master);
  ASSERT_NE(slave, nullptr);
  EXPECT_TRUE(master->isOpen());
  ASSERT_EQ(slave->write(bytesOf("again")), 5U);
  EXPECT_EQ(readExactly(*master, 5), "again");
  ASSERT_EQ(master->write(bytesOf("back")), 4U);
  EXPECT_EQ(readExactly(*slave, 4), "back") << "nothing written while closed may leak through";
  EXPECT_TRUE(master->isOpen());
}

TEST(PtyLink, SlaveSeesMasterClose) {
  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  auto slave = openSlave(*master);
  ASSERT_NE(slave, nullptr);
  master.reset();
  ASSERT_TRUE(waitFor(slave->fd(), POLLIN));
  std::array<uint8_t, 16> buffer{};
  EXPECT_EQ(slave->read(buffer), 0U);
  EXPECT_FALSE(slave->isOpen());
  EXPECT_EQ(slave->write(bytesOf("x")), 0U);
}

TEST(PtyLink, OpenPathErrorsNameThePath) {
  auto missing = PtyLink::openPath("/dev/pts/no-such-pty", 57600);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("/dev/pts/no-such-pty"), std::string::npos) << missing.error();

  auto master = openPairOrDie();
  ASSERT_NE(master, nullptr);
  auto odd_baud = PtyLink::openPath(master->slavePath(), 12345);
  ASSERT_FALSE(odd_baud.ok());
  EXPECT_NE(odd_baud.error().find("baud 12345"), std::string::npos) << odd_baud.error();

  auto not_a_tty = PtyLink::openPath("/dev/null", 57600);
  ASSERT_FALSE(not_a_tty.ok());
  EXPECT_NE(not_a_tty.error().find("not a terminal"), std::string::npos) << not_a_tty.error();
}

}  // namespace
}  // namespace autochroma::hal::linux_links
