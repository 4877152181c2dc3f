// The signed model protocol between the laser robot and a camera-only robot
// (app/model_link.hpp), over an in-memory link: a signed model is received,
// unsigned or badly signed frames are refused, and a malformed model is
// refused by the classifier with its field named.
#include "app/model_link.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "app/memory_link.hpp"
#include "freespace/trainer.hpp"
#include "link/messages.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"
#include "link/tunnel_chunks.hpp"

namespace autochroma::app {
namespace {

// A hand clock for both ends: the signatures' timestamps move with it.
struct FakeClock {
  int64_t now_us = 1'700'000'000'000'000;
  link::UnixClockUs fn() {
    return [this] { return now_us; };
  }
};

// A valid one-Gaussian model in normalised RGB.
models::FreeSpaceModel goodModel() {
  models::FreeSpaceModel m;
  auto* free = m.mutable_free();
  free->set_kind(models::FreeSpaceModel::GMM);
  free->set_space(models::FreeSpaceModel::NORMALIZED_RGB);
  auto* mix = free->mutable_mixture();
  mix->set_dims(2);
  mix->add_weights(1.0);
  mix->add_means(0.38);
  mix->add_means(0.34);
  for (double c : {0.001, 0.0, 0.0, 0.001})
    mix->add_covariances(c);
  m.set_theta(0.5);
  m.set_world("maze-normal");
  m.set_f_measure(0.8);
  return m;
}

struct Ends {
  MemoryLinkPair pair;
  FakeClock clock;
  link::SecretKey key = link::keyFromPassphrase("drive test");
  std::vector<std::string> server_log, client_log;
  ModelServer server{pair.a(), key, [this](const std::string& l) { server_log.push_back(l); },
                     clock.fn()};
  ModelClient client{pair.b(), key, [this](const std::string& l) { client_log.push_back(l); }, 0.5,
                     clock.fn()};

  // Lets the two talk for `rounds` request intervals.
  bool exchange(int rounds) {
    for (int i = 0; i < rounds; ++i) {
      if (client.poll(clock.now_us)) return true;
      server.poll(clock.now_us);
      if (client.poll(clock.now_us)) return true;
      clock.now_us += 500'000;
    }
    return false;
  }
};

bool anyContains(const std::vector<std::string>& lines, const std::string& needle) {
  for (const std::string& l : lines)
    if (l.find(needle) != std::string::npos) return true;
  return false;
}

// Writes `model`'s envelope as TUNNEL chunks from system 1, signed by
// `signer` (nullptr: unsigned), as a forger would.
void forgeModel(hal::ByteLink& to, const models::FreeSpaceModel& model, link::Signer* signer) {
  link::Sender sender(kLaserRobotSystem, kRobotComponent);
  sender.setSigner(signer);
  link::ChunkSplitter splitter(kCameraRobotSystem, kRobotComponent);
  const auto chunks = splitter.split(modelEnvelope(model));
  ASSERT_TRUE(chunks) << chunks.error();
  for (const link::Tunnel& t : chunks.value())
    to.write(sender.encode(t).bytes());
}

TEST(ModelLink, ASignedModelIsRequestedServedAndReceived) {
  Ends e;
  e.server.setModel(goodModel());
  ASSERT_TRUE(e.exchange(4));
  ASSERT_TRUE(e.client.model());
  EXPECT_EQ(e.client.model()->world(), "maze-normal");
  EXPECT_EQ(e.server.stats().requests, 1U);
  auto built = freespace::FreeSpaceClassifier::fromMessage(*e.client.model());
  ASSERT_TRUE(built) << built.error();
  EXPECT_TRUE(built.value().trained());
  EXPECT_TRUE(anyContains(e.client_log, "received a signed FreeSpaceModel"));
}

TEST(ModelLink, BeforeTheModelIsLearntTheServerSaysNotYetAndTheClientKeepsAsking) {
  Ends e;
  EXPECT_FALSE(e.exchange(3));
  EXPECT_GE(e.server.stats().not_ready, 2U);
  EXPECT_TRUE(anyContains(e.client_log, "has no model yet"));
  e.server.setModel(goodModel());
  EXPECT_TRUE(e.exchange(3));
}

TEST(ModelLink, UnsignedModelFramesAreRefused) {
  Ends e;
  forgeModel(e.pair.a(), goodModel(), nullptr);
  EXPECT_FALSE(e.client.poll(e.clock.now_us));
  EXPECT_FALSE(e.client.model());
  EXPECT_GE(e.client.stats().unsigned_refused, 1U);
  EXPECT_TRUE(anyContains(e.client_log, "refused an unsigned TUNNEL"));
}

TEST(ModelLink, AModelSignedWithAnotherKeyIsDropped) {
  Ends e;
  link::Signer wrong(link::keyFromPassphrase("not the key"), 0, e.clock.fn());
  forgeModel(e.pair.a(), goodModel(), &wrong);
  EXPECT_FALSE(e.client.poll(e.clock.now_us));
  EXPECT_FALSE(e.client.model());
  EXPECT_GE(e.client.stats().bad_signatures, 1U);
  EXPECT_TRUE(anyContains(e.client_log, "signature failed"));
}

TEST(ModelLink, UnsignedRequestsAreDeniedAndGetNoModel) {
  Ends e;
  e.server.setModel(goodModel());
  link::Sender unsigned_sender(kCameraRobotSystem, kRobotComponent);
  link::CommandLong request;
  request.target_system = kLaserRobotSystem;
  request.command = kCmdRequestMessage;
  request.param[0] = static_cast<float>(link::Tunnel::kId);
  e.pair.b().write(unsigned_sender.encode(request).bytes());
  e.server.poll(e.clock.now_us);
  EXPECT_EQ(e.server.stats().unsigned_refused, 1U);
  EXPECT_EQ(e.server.stats().requests, 0U);
  EXPECT_TRUE(anyContains(e.server_log, "refused an unsigned model request"));
  // The answer (signed) says DENIED; no TUNNEL follows it.
  EXPECT_FALSE(e.client.poll(e.clock.now_us));
  EXPECT_TRUE(anyContains(e.client_log, "denied"));
}

TEST(ModelLink, AMalformedModelArrivesSignedButTheClassifierRefusesItNamingTheField) {
  Ends e;
  models::FreeSpaceModel bad = goodModel();
  bad.mutable_free()->set_kind(models::FreeSpaceModel::HISTOGRAM);
  bad.mutable_free()->set_space(models::FreeSpaceModel::RGB);
  bad.mutable_free()->mutable_histogram()->set_bins_per_channel(0);
  e.server.setModel(bad);
  ASSERT_TRUE(e.exchange(4));
  auto built = freespace::FreeSpaceClassifier::fromMessage(*e.client.model());
  ASSERT_FALSE(built);
  EXPECT_NE(built.error().find("free.histogram.bins_per_channel"), std::string::npos)
      << built.error();
}

TEST(ModelLink, AnEnvelopeThatIsNotAModelIsIgnored) {
  Ends e;
  link::Signer signer(e.key, 0, e.clock.fn());
  link::Sender sender(kLaserRobotSystem, kRobotComponent);
  sender.setSigner(&signer);
  link::ChunkSplitter splitter(kCameraRobotSystem, kRobotComponent);
  const std::vector<uint8_t> junk = {0xFF, 0xFF, 0xFF, 0x01};
  const auto chunks = splitter.split(junk);
  ASSERT_TRUE(chunks);
  for (const link::Tunnel& t : chunks.value())
    e.pair.a().write(sender.encode(t).bytes());
  EXPECT_FALSE(e.client.poll(e.clock.now_us));
  EXPECT_TRUE(anyContains(e.client_log, "not a FreeSpaceModel"));
}

}  // namespace
}  // namespace autochroma::app
