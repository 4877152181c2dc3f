#include "link/signing.hpp"

#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "link/byte_order.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::append;
using testing::sampleHeartbeat;
using testing::toVector;

constexpr int64_t kUnix2024Us = 1'704'067'200'000'000;  // 2024-01-01 00:00:00 UTC

SecretKey testKey(uint8_t seed) {
  SecretKey key{};
  for (size_t k = 0; k < key.size(); ++k)
    key[k] = static_cast<uint8_t>(seed + 13 * k);
  return key;
}

// A clock the test moves by hand.
struct ManualClock {
  int64_t now_us = kUnix2024Us;
  UnixClockUs fn() {
    return [this] { return now_us; };
  }
};

// One-shot SHA-256, a separate path from the library's reused context.
std::vector<uint8_t> sha256(const std::vector<uint8_t>& data) {
  std::vector<uint8_t> out(32);
  unsigned int n = 0;
  EXPECT_EQ(EVP_Digest(data.data(), data.size(), out.data(), &n, EVP_sha256(), nullptr), 1);
  return out;
}

TEST(Signing, TimestampUnitsAndEpoch) {
  EXPECT_EQ(signingTimestampFromUnixUs(kSigningEpochUnixS * 1'000'000), 0u);
  EXPECT_EQ(signingTimestampFromUnixUs(kSigningEpochUnixS * 1'000'000 + 1'000'000), 100'000u);
  EXPECT_EQ(signingTimestampFromUnixUs(0), 0u);  // before 2015
}

TEST(Signing, SignedFrameLayoutMatchesTheSpecification) {
  ManualClock clock;
  const SecretKey key = testKey(1);
  Signer signer(key, /*link_id=*/7, clock.fn());
  Sender sender(1, 1);
  sender.setSigner(&signer);
  const FrameBytes f = sender.encode(sampleHeartbeat());
  const FrameView v = f.view();
  ASSERT_TRUE(v.isSigned());
  EXPECT_EQ(v.incompatFlags(), kIncompatSigned);
  EXPECT_EQ(f.size, kHeaderLen + 9 + kChecksumLen + kSignatureLen);
  const auto sig = v.signature();
  EXPECT_EQ(sig[0], 7);
  EXPECT_EQ(wire::getU48(sig.data(), 1), signingTimestampFromUnixUs(clock.now_us));
  // SHA-256(key + header + payload + CRC + link_id + timestamp), first 6 bytes.
  std::vector<uint8_t> hashed(key.begin(), key.end());
  append(hashed, f.bytes().first(f.size - 6));
  const std::vector<uint8_t> digest = sha256(hashed);
  EXPECT_EQ(toVector(sig.subspan(7)), std::vector<uint8_t>(digest.begin(), digest.begin() + 6));
}

TEST(Signing, GoldenSignedHeartbeat) {
  // Computed outside this library (Python hashlib and a hand-written CRC):
  // key 00 01 .. 1F, link 3, timestamp 0x0102030405, HEARTBEAT seq 239.
  const std::vector<uint8_t> expected = {0xFD, 0x09, 0x01, 0x00, 0xEF, 0x01, 0x01, 0x00, 0x00,
                                         0x00, 0x05, 0x00, 0x00, 0x00, 0x02, 0x03, 0x59, 0x03,
                                         0x03, 0xF7, 0x08, 0x03, 0x05, 0x04, 0x03, 0x02, 0x01,
                                         0x00, 0xA4, 0x3D, 0x02, 0x41, 0x89, 0xE1};
  SecretKey key{};
  for (size_t k = 0; k < key.size(); ++k)
    key[k] = static_cast<uint8_t>(k);
  constexpr int64_t kUnixUs = kSigningEpochUnixS * 1'000'000 + int64_t{0x0102030405} * 10;
  Signer signer(key, 3, [] { return kUnixUs; });
  Sender sender(1, 1);
  sender.setSigner(&signer);
  for (int k = 0; k < 239; ++k)
    (void)sender.encode(sampleHeartbeat(), Sender::Signing::kNever);
  EXPECT_EQ(toVector(sender.encode(sampleHeartbeat()).bytes()), expected);
  Verifier verifier(key);
  EXPECT_EQ(verifier.verify(FrameView(expected)), VerifyResult::kAccepted);
}

TEST(Signing, TimestampsStrictlyIncreaseWhenTheClockStands) {
  ManualClock clock;
  Signer signer(testKey(1), 0, clock.fn());
  Sender sender(1, 1);
  sender.setSigner(&signer);
  uint64_t last = 0;
  for (int k = 0; k < 100; ++k) {
    if (k == 50) clock.now_us -= 5'000'000;  // the clock steps back 5 s
    const FrameBytes f = sender.encode(sampleHeartbeat());
    const uint64_t ts = wire::getU48(f.view().signature().data(), 1);
    ASSERT_GT(ts, last);
    last = ts;
  }
  EXPECT_EQ(last, signingTimestampFromUnixUs(kUnix2024Us) + 99);
  clock.now_us += 60'000'000;
  EXPECT_EQ(wire::getU48(sender.encode(sampleHeartbeat()).view().signature().data(), 1),
            signingTimestampFromUnixUs(kUnix2024Us + 55'000'000));
}

TEST(Signing, RestoredTimestampWinsOverAnEarlierClock) {
  ManualClock clock;
  Signer signer(testKey(1), 0, clock.fn());
  const uint64_t stored = signingTimestampFromUnixUs(kUnix2024Us) + 1'000'000;
  signer.restoreTimestamp(stored);
  Sender sender(1, 1);
  sender.setSigner(&signer);
  EXPECT_EQ(wire::getU48(sender.encode(sampleHeartbeat()).view().signature().data(), 1),
            stored + 1);
}

TEST(Signing, UnsignedWhenAskedOrWithoutSigner) {
  ManualClock clock;
  Signer signer(testKey(1), 0, clock.fn());
  Sender sender(1, 1);
  EXPECT_FALSE(sender.encode(sampleHeartbeat()).view().isSigned());
  sender.setSigner(&signer);
  EXPECT_FALSE(sender.encode(sampleHeartbeat(), Sender::Signing::kNever).view().isSigned());
  EXPECT_TRUE(sender.encode(sampleHeartbeat()).view().isSigned());
}

struct SignedLink {
  ManualClock clock;
  Signer signer{testKey(1), 0, clock.fn()};
  Sender sender{1, 1};
  SignedLink() { sender.setSigner(&signer); }
};

TEST(Verifier, AcceptsTheRightKey) {
  SignedLink link;
  Verifier verifier(testKey(1));
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(verifier.verify(link.sender.encode(sampleHeartbeat()).view()),
              VerifyResult::kAccepted);
  EXPECT_EQ(verifier.stats().accepted, 10u);
}

TEST(Verifier, RejectsAWrongKey) {
  SignedLink link;
  Verifier verifier(testKey(2));
  EXPECT_EQ(verifier.verify(link.sender.encode(sampleHeartbeat()).view()),
            VerifyResult::kBadSignature);
  EXPECT_EQ(verifier.stats().bad_signature, 1u);
  EXPECT_EQ(verifier.stats().accepted, 0u);
}

TEST(Verifier, RejectsAReplayedFrame) {
  SignedLink link;
  Verifier verifier(testKey(1));
  const FrameBytes first = link.sender.encode(sampleHeartbeat());
  const FrameBytes second = link.sender.encode(sampleHeartbeat());
  EXPECT_EQ(verifier.verify(first.view()), VerifyResult::kAccepted);
  EXPECT_EQ(verifier.verify(second.view()), VerifyResult::kAccepted);
  EXPECT_EQ(verifier.verify(first.view()), VerifyResult::kReplayed);
  EXPECT_EQ(verifier.verify(second.view()), VerifyResult::kReplayed);
  EXPECT_EQ(verifier.stats().replayed, 2u);
}

TEST(Verifier, RejectsAStaleTimestampOnAnotherStream) {
  ManualClock clock;
  Signer signer(testKey(1), 0, clock.fn());
  Sender a(1, 1);
  Sender b(2, 1);
  a.setSigner(&signer);
  const FrameBytes old_b = [&] {
    b.setSigner(&signer);
    return b.encode(sampleHeartbeat());
  }();
  clock.now_us += 61'000'000;  // a minute and a second later
  Verifier verifier(testKey(1));
  EXPECT_EQ(verifier.verify(a.encode(sampleHeartbeat()).view()), VerifyResult::kAccepted);
  EXPECT_EQ(verifier.verify(old_b.view()), VerifyResult::kStale);
  EXPECT_EQ(verifier.stats().stale, 1u);

  // The window is a parameter: two minutes lets the same frame through.
  Verifier lenient(testKey(1), 2 * kDefaultStaleWindow10us);
  EXPECT_EQ(lenient.verify(a.encode(sampleHeartbeat()).view()), VerifyResult::kAccepted);
  EXPECT_EQ(lenient.verify(old_b.view()), VerifyResult::kAccepted);
}

TEST(Verifier, StreamsAreSeparatedByLinkId) {
  ManualClock clock;
  Signer link0(testKey(1), 0, clock.fn());
  Signer link1(testKey(1), 1, clock.fn());
  Sender s(1, 1);
  s.setSigner(&link0);
  const FrameBytes on0 = s.encode(sampleHeartbeat());
  s.setSigner(&link1);
  const FrameBytes on1 = s.encode(sampleHeartbeat());  // same timestamp, other link
  Verifier verifier(testKey(1));
  EXPECT_EQ(verifier.verify(on0.view()), VerifyResult::kAccepted);
  EXPECT_EQ(verifier.verify(on1.view()), VerifyResult::kAccepted);
}

TEST(Verifier, UnsignedFramesAreReportedNotCounted) {
  Sender s(1, 1);
  Verifier verifier(testKey(1));
  EXPECT_EQ(verifier.verify(s.encode(sampleHeartbeat()).view()), VerifyResult::kUnsigned);
  EXPECT_STREQ(toString(VerifyResult::kStale), "stale timestamp");
}

TEST(Verifier, ParserDropsForgedAndReplayedFrames) {
  SignedLink link;
  ManualClock other_clock;
  Signer forger(testKey(9), 0, other_clock.fn());
  Sender forged_sender(1, 1);
  forged_sender.setSigner(&forger);

  std::vector<uint8_t> stream;
  const FrameBytes good = link.sender.encode(sampleHeartbeat(1));
  append(stream, good.bytes());
  append(stream, forged_sender.encode(sampleHeartbeat(2)).bytes());
  append(stream, good.bytes());  // replay
  append(stream, link.sender.encode(sampleHeartbeat(3), Sender::Signing::kNever).bytes());
  append(stream, link.sender.encode(sampleHeartbeat(4)).bytes());

  Verifier verifier(testKey(1));
  FrameParser parser(&verifier);
  std::vector<FrameBytes> out;
  parser.feed(stream, out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_TRUE(out[0].view().authenticated());
  EXPECT_FALSE(out[1].view().authenticated());  // the unsigned one: the caller decides
  EXPECT_FALSE(out[1].view().isSigned());
  EXPECT_TRUE(out[2].view().authenticated());
  EXPECT_EQ(parser.stats().signature_failures, 2u);
  EXPECT_EQ(verifier.stats().bad_signature, 1u);
  EXPECT_EQ(verifier.stats().replayed, 1u);
  EXPECT_EQ(parser.stats().bytes_in,
            parser.stats().bytes_in_frames + parser.stats().bytes_discarded);
}

TEST(Verifier, NoBitFlipOfASignedFrameIsAccepted) {
  SignedLink link;
  const FrameBytes victim = link.sender.encode(ParamSet{.target_system = 1,
                                                        .target_component = 1,
                                                        .param_id = "GAIN",
                                                        .param_value = 2.5f,
                                                        .param_type = 9});
  const FrameBytes next = link.sender.encode(sampleHeartbeat());
  for (size_t bit = 0; bit < victim.size * 8; ++bit) {
    std::vector<uint8_t> stream = toVector(victim.bytes());
    stream[bit / 8] ^= static_cast<uint8_t>(1u << (bit % 8));
    append(stream, next.bytes());
    stream.insert(stream.end(), kMaxFrameLen, 0);
    Verifier verifier(testKey(1));
    FrameParser parser(&verifier);
    std::vector<FrameBytes> out;
    parser.feed(stream, out);
    ASSERT_EQ(out.size(), 1u) << "bit " << bit;
    EXPECT_EQ(toVector(out[0].bytes()), toVector(next.bytes())) << "bit " << bit;
    EXPECT_TRUE(out[0].view().authenticated());
  }
}

class KeyFile : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() /
      ("autochroma_link_keys_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, size_t size) {
    const std::string path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    for (size_t k = 0; k < size; ++k)
      out.put(static_cast<char>(k));
    return path;
  }
};

TEST_F(KeyFile, Loads32Bytes) {
  const auto key = loadKeyFile(write("good.key", 32));
  ASSERT_TRUE(key.ok()) << key.error();
  EXPECT_EQ(key.value()[0], 0);
  EXPECT_EQ(key.value()[31], 31);
}

TEST_F(KeyFile, WrongSizeNamesTheFileAndTheSize) {
  const std::string short_path = write("short.key", 31);
  const auto short_key = loadKeyFile(short_path);
  ASSERT_FALSE(short_key.ok());
  EXPECT_EQ(short_key.error(), short_path + ": key file has 31 bytes, expected exactly 32");
  const std::string long_path = write("long.key", 100);
  const auto long_key = loadKeyFile(long_path);
  ASSERT_FALSE(long_key.ok());
  EXPECT_EQ(long_key.error(), long_path + ": key file has 100 bytes, expected exactly 32");
}

TEST_F(KeyFile, MissingFileIsNamed) {
  const std::string path = (dir_ / "absent.key").string();
  const auto key = loadKeyFile(path);
  ASSERT_FALSE(key.ok());
  EXPECT_EQ(key.error().rfind(path + ": cannot open key file: ", 0), 0u) << key.error();
}

TEST(Signing, PassphraseKeyIsItsSha256) {
  const SecretKey abc = keyFromPassphrase("abc");
  // FIPS 180-2 example: SHA-256("abc") = ba7816bf 8f01cfea ...
  EXPECT_EQ(abc[0], 0xBA);
  EXPECT_EQ(abc[1], 0x78);
  EXPECT_EQ(abc[2], 0x16);
  EXPECT_EQ(abc[3], 0xBF);
  EXPECT_EQ(abc[31], 0xAD);
  EXPECT_NE(keyFromPassphrase("abd"), abc);
}

}  // namespace
}  // namespace autochroma::link
